import puppeteer from 'puppeteer-core';
const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', headless: true, args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu'] });
for (const f of process.argv.slice(2)) {
  for (let run = 0; run < 3; ++run) {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 1000 });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    const t0 = Date.now();
    await page.goto('file://' + f, { waitUntil: 'load' });
    await page.waitForFunction(() => window.handReport?.ready, { timeout: 60000 });
    const ms = Date.now() - t0;
    const info = await page.evaluate(() => ({ error: window.handReport.error, frames: window.handReport.frames, plots: window.handReport.plots.map(p => p.points) }));
    console.log(f.split('/').pop(), 'run', run, 'load', ms, 'ms', JSON.stringify(info), 'errors', errors.length);
    await page.close();
  }
}
await browser.close();
