// Load times of HTML reports in Debian's headless Chromium (software WebGL),
// as the README's figures were measured: from navigation until the page says
// it is ready (window.handReport.ready), a fresh page each time.
//   usage: node planner/report/test/measure_load.mjs FILE.html [LOADS]
//   environment: CHROMIUM (default /usr/bin/chromium)
import { existsSync, statSync } from 'node:fs';
import { resolve } from 'node:path';
import puppeteer from 'puppeteer-core';

const [file, loadsText = '3'] = process.argv.slice(2);
const loads = Number(loadsText);
if (!file || !existsSync(file) || !Number.isInteger(loads) || loads < 1) {
  console.error('usage: node planner/report/test/measure_load.mjs FILE.html [LOADS]');
  process.exit(2);
}
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-gpu', '--no-first-run', '--disable-extensions'],
});
const times = [];
try {
  for (let i = 0; i < loads; ++i) {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 1000 });
    const start = Date.now();
    await page.goto(`file://${resolve(file)}`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.handReport?.ready === true, { timeout: 60000 });
    times.push((Date.now() - start) / 1000);
    await page.close();
  }
} finally {
  await browser.close();
}
console.log(`${file}: ${(statSync(file).size / 1e6).toFixed(2)} MB, loaded in ` +
  `${times.map((t) => t.toFixed(2)).join(', ')} s`);
