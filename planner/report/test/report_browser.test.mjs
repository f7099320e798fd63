// Browser tests of the HTML session report (issue 17), in Debian's headless
// Chromium driven by puppeteer-core: the default session's page loads with
// no console error, its 3-D canvas is not blank and shows the hand moving,
// its plots hold the data's series and points, its summary is the JSON
// report's, and a truncated or corrupted file gives a readable error.
// Screenshots at three moments go to the output folder.
//   environment: HAND_REPORT_HTML (the default session's report),
//   HAND_REPORT_JSON (its --report), HAND_REPORT_OUT (screenshots and the
//   damaged copies), HAND_PLAN_HTML and HAND_PLAN_JSON (a plan's report and
//   --json), HAND_HANDCTL_HTML (a handctl run's report), CHROMIUM (default
//   /usr/bin/chromium)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import puppeteer from 'puppeteer-core';

const htmlPath = process.env.HAND_REPORT_HTML;
const jsonPath = process.env.HAND_REPORT_JSON;
const outDir = process.env.HAND_REPORT_OUT ?? '.';
const chromium = process.env.CHROMIUM ?? '/usr/bin/chromium';
const kLoadLimitMs = 5000;

let browser;

before(async () => {
  assert.ok(htmlPath && existsSync(htmlPath), `HAND_REPORT_HTML (${htmlPath}) is not a file`);
  assert.ok(jsonPath && existsSync(jsonPath), `HAND_REPORT_JSON (${jsonPath}) is not a file`);
  assert.ok(existsSync(chromium), `no Chromium at ${chromium} (toolchain/install-deps.sh installs it)`);
  mkdirSync(outDir, { recursive: true });
  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    // Software WebGL: the test machines have no GPU. --no-sandbox: CI runs as root.
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-gpu', '--no-first-run', '--disable-extensions'],
  });
});

after(async () => {
  await browser?.close();
});

// Opens a file; returns the page, its console errors and the load time.
async function open(file) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 1000 });
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(error.message));
  // Nothing may come from the network: the page is self-contained.
  await page.setRequestInterception(true);
  const requests = [];
  page.on('request', (request) => {
    if (!request.url().startsWith('file:') && !request.url().startsWith('data:')) {
      requests.push(request.url());
      request.abort();
    } else {
      request.continue();
    }
  });
  const start = Date.now();
  await page.goto(`file://${file}`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.handReport?.ready === true, { timeout: 30000 });
  return { page, errors, requests, loadMs: Date.now() - start };
}

const data = () => JSON.parse(
  readFileSync(htmlPath, 'utf8').match(/<script id="session-data" type="application\/json">([\s\S]*?)<\/script>/)[1]);

test('the default report loads within 5 s, with no console error and no network request', async () => {
  const { page, errors, requests, loadMs } = await open(htmlPath);
  console.log(`load time ${loadMs} ms for ${readFileSync(htmlPath).length} bytes`);
  assert.deepEqual(errors, []);
  assert.deepEqual(requests, []);
  assert.equal(await page.evaluate(() => window.handReport.error), null);
  assert.ok(loadMs < kLoadLimitMs, `load took ${loadMs} ms`);
  await page.close();
});

test('the 3-D canvas is not blank, and moving from the start to the hold moves the hand', async () => {
  const { page } = await open(htmlPath);
  const report = data();
  const holdingIndex = report.states.indexOf('holding');
  const firstHold = report.replay.state.indexOf(holdingIndex);
  assert.ok(firstHold > 0, 'the default session reaches holding');
  const firstPreshape = report.replay.state.indexOf(report.states.indexOf('preshape'));
  assert.ok(firstPreshape > 0, 'the default session shows a pre-shape');
  const frames = { start: 0, preshape: firstPreshape, hold: firstHold + 25 };
  const at = {};
  for (const [name, frame] of Object.entries(frames)) {
    at[name] = await page.evaluate((f) => {
      window.handReport.setFrame(f);
      return { variance: window.handReport.canvasVariance(), box: window.handReport.handScreenBox() };
    }, Math.min(frame, report.replay.t.length - 1));
    const scene = await page.$('#scene');
    await scene.screenshot({ path: join(outDir, `report_${name}.png`) });
    assert.ok(at[name].variance > 50, `the canvas at ${name} is blank (grey variance ${at[name].variance})`);
  }
  // The pixels around the hand (its screen box at the start and at the
  // hold) differ between those two frames.
  const box = {
    x0: Math.min(at.start.box.x0, at.hold.box.x0), y0: Math.min(at.start.box.y0, at.hold.box.y0),
    x1: Math.max(at.start.box.x1, at.hold.box.x1), y1: Math.max(at.start.box.y1, at.hold.box.y1),
  };
  const region = (frame) => page.evaluate((f, b) => {
    window.handReport.setFrame(f);
    return window.handReport.regionGrey(b);
  }, frame, box);
  const startPixels = await region(frames.start);
  const holdPixels = await region(frames.hold);
  assert.ok(startPixels.length > 1000, `the hand's screen region is too small (${startPixels.length} pixels)`);
  let changed = 0;
  for (let i = 0; i < startPixels.length; ++i) if (Math.abs(startPixels[i] - holdPixels[i]) > 20) ++changed;
  const fraction = changed / startPixels.length;
  console.log(`hand region ${startPixels.length} pixels, ${(100 * fraction).toFixed(1)} % changed from start to hold`);
  assert.ok(fraction > 0.05, `only ${(100 * fraction).toFixed(1)} % of the hand's region changed`);
  await page.screenshot({ path: join(outDir, 'report_page.png'), fullPage: true });
  await page.close();
});

test('each plot draws the data series, one point per 20 ms frame', async () => {
  const { page } = await open(htmlPath);
  const report = data();
  const file = JSON.parse(readFileSync(jsonPath, 'utf8'));
  // The session's own length, from handsim's report: a frame every 20 ms
  // from 20 ms after arming.
  const frames = Math.floor(file.simulated_s / 0.02 + 1e-6);
  const p = report.plots;
  assert.equal(p.t.length, frames);
  const dofSeries = report.dof_names.flatMap((_, i) => [p.dofs_measured_rad[i], p.dofs_setpoint_rad[i]]);
  const h = report.histograms;
  const expected = [
    ['interaction state', [p.state]],
    ['wrist to the selected grasp (m)', [p.distance_m]],
    ['joint setpoints and measured angles (rad)', dofSeries],
    ['planner: solutions shown and best ε', [p.solutions, p.best_epsilon]],
    ['planner: closings per second (over the last 1 s)', [p.closings_per_s]],
    ['CAN bus load (fraction of 1 Mbit/s)', [p.can_load]],
    [/^RT wake-up latency/, [h.wake_latency.counts], h.wake_latency.bins_us],
    [/^RT compute time/, [h.compute.counts], h.compute.bins_us],
  ];
  const plots = await page.evaluate(() => window.handReport.plots);
  assert.equal(plots.length, expected.length);
  expected.forEach(([title, series, x], i) => {
    if (title instanceof RegExp) assert.match(plots[i].title, title);
    else assert.equal(plots[i].title, title);
    assert.equal(plots[i].series, series.length, `${plots[i].title}: series`);
    assert.deepEqual(plots[i].data[0], x ?? p.t, `${plots[i].title}: x values`);
    series.forEach((values, k) => assert.deepEqual(plots[i].data[k + 1], values, `${plots[i].title}: series ${k}`));
  });
  // The histograms hold every RT cycle.
  assert.equal(h.compute.counts.reduce((a, b) => a + b, 0) + h.compute.overflow, file.rt.cycles);
  // One uPlot canvas per plot on the page.
  assert.equal(await page.$$eval('figure.plot canvas', (c) => c.length), expected.length);
  await page.close();
});

test('the summary shown is the JSON report handsim wrote', async () => {
  const { page } = await open(htmlPath);
  const file = JSON.parse(readFileSync(jsonPath, 'utf8'));
  const shown = await page.evaluate(() => ({
    text: document.getElementById('summary').textContent,
    report: window.handReport.summary.report,
  }));
  // (Through JSON: the page's -0.0 arrives as 0.)
  assert.deepEqual(shown.report, JSON.parse(JSON.stringify(file)));
  const number = (pattern) => {
    const m = shown.text.match(pattern);
    assert.ok(m, `the summary has no ${pattern}`);
    return Number(m[1]);
  };
  assert.equal(number(/epsilon: ([0-9.]+)/), Number(file.epsilon.toFixed(4)));
  assert.equal(number(/first pre-shape: ([0-9.]+) s/), Number(file.time_to_first_preshape_s.toFixed(2)));
  assert.equal(number(/close pressed: ([0-9.]+) s/), Number(file.time_to_close_s.toFixed(2)));
  assert.equal(number(/rt: ([0-9]+) cycles/), file.rt.cycles);
  assert.equal(number(/([0-9]+) closings/), file.planner.stage2_closings);
  assert.match(shown.text, file.grasp_held ? /grasp held: yes/ : /grasp held: no/);
  await page.close();
});

async function damaged(name, transform) {
  const text = readFileSync(htmlPath, 'utf8');
  const file = join(outDir, name);
  writeFileSync(file, transform(text));
  const { page, errors } = await open(file);
  const shown = await page.evaluate(() => {
    const box = document.getElementById('error');
    return { hidden: box.hidden, text: box.textContent, error: window.handReport.error };
  });
  await page.close();
  return { shown, errors };
}

test('a truncated file shows a readable error, not a blank page', async () => {
  // Cut in the middle of the data, as a download that stopped would.
  const { shown } = await damaged('report_truncated.html', (t) => {
    const start = t.indexOf('<script id="session-data"');
    return t.slice(0, start + Math.floor((t.length - start) / 2));
  });
  assert.equal(shown.hidden, false);
  assert.match(shown.text, /This report cannot be shown: .*(not valid JSON|truncated)/);
});

test('a corrupted file names what is wrong', async () => {
  // Valid JSON, but a frame's link poses are missing.
  const { shown } = await damaged('report_corrupted.html', (t) => t.replace(/"links":\[(-?[0-9.e-]+),/, '"links":['));
  assert.equal(shown.hidden, false);
  assert.match(shown.text, /replay\.links has [0-9]+ numbers where [0-9]+ were expected/);
  const garbage = await damaged('report_garbage.html', (t) => t.replace(/"positions":\[/, '"positions":[x'));
  assert.match(garbage.shown.text, /not valid JSON/);
});

// grasp-tool plan --html: HAND_PLAN_HTML and HAND_PLAN_JSON (its --json).
const planHtml = process.env.HAND_PLAN_HTML;
const planJson = process.env.HAND_PLAN_JSON;

test('the plan report shows each solution the planner printed, at its link poses', async () => {
  assert.ok(planHtml && existsSync(planHtml), `HAND_PLAN_HTML (${planHtml}) is not a file`);
  const printed = JSON.parse(readFileSync(planJson, 'utf8'));
  assert.ok(printed.solutions.length > 0, 'the plan fixture found no solution');
  const { page, errors, requests } = await open(planHtml);
  assert.deepEqual(errors, []);
  assert.deepEqual(requests, []);
  const shown = await page.evaluate(() => ({
    kind: window.handReport.kind,
    frames: window.handReport.frames,
    plots: window.handReport.plots,
    report: window.handReport.summary.report,
    variance: window.handReport.canvasVariance(),
  }));
  assert.equal(shown.kind, 'plan');
  assert.equal(shown.frames, printed.solutions.length);
  // (Through JSON: the page's -0.0 arrives as 0.)
  assert.deepEqual(shown.report, JSON.parse(JSON.stringify(printed)));
  assert.ok(shown.variance > 50, `the canvas is blank (grey variance ${shown.variance})`);
  for (const plot of shown.plots) {
    assert.equal(plot.points, printed.solutions.length, `${plot.title}: points`);
  }
  // The page's link poses are the printed X_ObjectLink (row-major 4x4).
  const embedded = JSON.parse(readFileSync(planHtml, 'utf8')
    .match(/<script id="session-data" type="application\/json">([\s\S]*?)<\/script>/)[1]);
  const names = embedded.scene.links.map((l) => l.name);
  printed.solutions.forEach((solution, rank) => {
    names.forEach((name, l) => {
      const X = solution.X_ObjectLink[name];
      const p = embedded.solutions[rank].links.slice(7 * l, 7 * l + 3);
      [X[3], X[7], X[11]].forEach((v, axis) =>
        assert.ok(Math.abs(v - p[axis]) < 1e-4, `solution ${rank} link ${name} axis ${axis}: ${v} vs ${p[axis]}`));
      // The orientation: the quaternion (x, y, z, w) as a rotation matrix.
      const [x, y, z, w] = embedded.solutions[rank].links.slice(7 * l + 3, 7 * l + 7);
      const R = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
      ];
      for (let r = 0; r < 3; ++r) {
        for (let c = 0; c < 3; ++c) {
          assert.ok(Math.abs(R[r][c] - X[4 * r + c]) < 1e-3, `solution ${rank} link ${name} R[${r}][${c}]`);
        }
      }
    });
    assert.equal(embedded.solutions[rank].contacts.length, solution.contacts.length);
  });
  await page.evaluate((last) => window.handReport.setFrame(last), printed.solutions.length - 1);
  await (await page.$('#scene')).screenshot({ path: join(outDir, 'plan_last_solution.png') });
  await page.close();
});

const handctlHtml = process.env.HAND_HANDCTL_HTML;

// handctl run --html's page (written by handctl_report_threads_tests from a
// ControllerSession that ran on real threads): the same page, titled as a
// handctl run, with the plots it has and the bus load said to be missing.
test("handctl's run report loads, titled as a handctl run, and says it has no bus load", async () => {
  assert.ok(handctlHtml && existsSync(handctlHtml), `HAND_HANDCTL_HTML (${handctlHtml}) is not a file`);
  const { page, errors, requests } = await open(handctlHtml);
  assert.deepEqual(errors, []);
  assert.deepEqual(requests, []);
  const embedded = JSON.parse(readFileSync(handctlHtml, 'utf8')
    .match(/<script id="session-data" type="application\/json">([\s\S]*?)<\/script>/)[1]);
  const shown = await page.evaluate(() => ({
    title: document.getElementById('title').textContent,
    summary: document.getElementById('summary').textContent,
    frames: window.handReport.frames,
    plots: window.handReport.plots.map((p) => p.title),
    variance: window.handReport.canvasVariance(),
  }));
  assert.match(shown.title, /^handctl run test\.yaml: barrett hand, mug, hardware, best effort$/);
  assert.equal(shown.summary, embedded.summary.text);
  assert.equal(shown.frames, embedded.replay.t.length);
  assert.ok(shown.variance > 50, `the canvas is blank (grey variance ${shown.variance})`);
  assert.ok(shown.plots.includes('CAN bus load (fraction of 1 Mbit/s): not recorded in this run'),
    `plots: ${shown.plots.join(' | ')}`);
  await page.screenshot({ path: join(outDir, 'handctl_report_page.png'), fullPage: true });
  await page.close();
});
