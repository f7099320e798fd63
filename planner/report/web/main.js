// The report page: reads the data, then builds the session report (a 3-D
// replay on a time slider, with plots on the same time axis) or the plan
// report (the planner's solutions on a slider, ranked, with their contacts).
// window.handReport is for the browser tests (planner/report/test/): what was
// built and how to move the slider.
import { readReportData } from './session_data.js';
import { SceneView } from './scene_view.js';
import { makePlanPlots, makePlots } from './plots.js';

function showError(message) {
  const box = document.getElementById('error');
  box.textContent = `This report cannot be shown: ${message}`;
  box.hidden = false;
  document.getElementById('report').hidden = true;
  window.handReport = { ready: true, error: message };
}

function nearestFrame(times, t) {
  let low = 0;
  let high = times.length - 1;
  while (low < high) {
    const mid = (low + high) >> 1;
    if (times[mid] < t) low = mid + 1;
    else high = mid;
  }
  return low > 0 && t - times[low - 1] < times[low] - t ? low - 1 : low;
}

// What both kinds show: title, summary, the 3-D view and the slider.
function common(data, framing, path) {
  const { session } = data;
  // A session is handsim's (a scenario) or handctl's (its configuration).
  const what = data.kind === 'plan' ? session.scenario
    : session.program === 'handctl' ? `handctl run ${session.scenario}` : `handsim session ${session.scenario}`;
  document.getElementById('title').textContent =
    `${what}: ${session.hand} hand, ${session.object}, ${session.mode}`;
  document.title = document.getElementById('title').textContent;
  document.getElementById('summary').textContent = data.summary.text;
  const view = new SceneView(document.getElementById('scene'), data.scene, { framing, path });
  return {
    view,
    slider: document.getElementById('time'),
    clock: document.getElementById('clock'),
    label: document.getElementById('state'),
    playButton: document.getElementById('play'),
  };
}

function testHooks(view, plots, extra) {
  window.handReport = {
    ready: true,
    error: null,
    // Each plot's title, series count and the values it draws (x first).
    plots: plots.map(({ title, plot }) => ({ title, series: plot.series.length - 1, points: plot.data[0].length, data: plot.data })),
    handScreenBox: () => view.handScreenBox(),
    canvasVariance: () => view.canvasVariance(),
    regionGrey: (box) => view.regionGrey(box),
    ...extra,
  };
}

function startSession(data) {
  const { replay, solutions } = data;
  const { view, slider, clock, label, playButton } = common(data, replay.links, replay.wrist);
  view.showContacts(data.grasp?.contacts ?? []);
  const linkCount = data.scene.links.length;
  slider.max = String(replay.t.length - 1);
  let frame = 0;
  const plots = makePlots(document.getElementById('plots'), data, () => replay.t[frame],
    (t) => setFrame(nearestFrame(replay.t, t)));

  function setFrame(index) {
    frame = Math.max(0, Math.min(replay.t.length - 1, index));
    slider.value = String(frame);
    clock.textContent = `${replay.t[frame].toFixed(2)} s`;
    label.textContent = data.states[replay.state[frame]] ?? '';
    view.placeHand(replay.links, frame * 7 * linkCount);
    view.showGhosts(replay.ghosts[frame].map((g) => [solutions[g].links, 0]));
    for (const { plot } of plots) plot.redraw(false, false);
  }
  slider.addEventListener('input', () => setFrame(Number(slider.value)));

  // Plays at the session's own pace.
  let playing = null;
  playButton.addEventListener('click', () => {
    if (playing !== null) {
      cancelAnimationFrame(playing);
      playing = null;
      playButton.textContent = 'play';
      return;
    }
    if (frame === replay.t.length - 1) setFrame(0);
    const wallStart = performance.now();
    const sessionStart = replay.t[frame];
    playButton.textContent = 'pause';
    const step = () => {
      const t = sessionStart + (performance.now() - wallStart) / 1000;
      setFrame(nearestFrame(replay.t, t));
      if (frame === replay.t.length - 1) {
        playing = null;
        playButton.textContent = 'play';
        return;
      }
      playing = requestAnimationFrame(step);
    };
    playing = requestAnimationFrame(step);
  });

  setFrame(0);
  testHooks(view, plots, {
    kind: 'session',
    frames: replay.t.length,
    setFrame,
    setTime: (t) => setFrame(nearestFrame(replay.t, t)),
    summary: data.summary,
  });
}

// The plan report: the slider picks a solution (best first); the hand is at
// its closed grasp with its contacts, its pre-shape as a ghost.
function startPlan(data) {
  const { solutions } = data;
  const framing = [data.start.links, ...solutions.map((s) => s.links)].flat();
  const { view, slider, clock, label, playButton } = common(data, framing, null);
  playButton.hidden = true;
  slider.max = String(Math.max(0, solutions.length - 1));
  let rank = 0;
  const plots = makePlanPlots(document.getElementById('plots'), data, () => rank, (r) => setRank(r));

  function setRank(index) {
    if (solutions.length === 0) {
      view.placeHand(data.start.links, 0);
      clock.textContent = 'no solution';
      label.textContent = '';
      return;
    }
    rank = Math.max(0, Math.min(solutions.length - 1, index));
    const s = solutions[rank];
    slider.value = String(rank);
    clock.textContent = `solution ${rank + 1} of ${solutions.length}`;
    label.textContent = `ε ${s.epsilon.toFixed(4)}${s.held === null ? '' : s.held ? ', held' : ', dropped'}`;
    view.placeHand(s.links, 0);
    view.showGhosts([[s.pregrasp_links, 0]]);
    view.showContacts(s.contacts);
    for (const { plot } of plots) plot.redraw(false, false);
  }
  slider.addEventListener('input', () => setRank(Number(slider.value)));
  setRank(0);
  testHooks(view, plots, { kind: 'plan', frames: solutions.length, setFrame: setRank, summary: data.summary });
}

function start() {
  let data;
  try {
    const element = document.getElementById('session-data');
    if (element === null) throw new Error('the file ends before its data (truncated?)');
    data = readReportData(element.textContent);
  } catch (error) {
    showError(error.message);
    return;
  }
  if (data.kind === 'plan') startPlan(data);
  else startSession(data);
}

window.addEventListener('DOMContentLoaded', () => {
  try {
    start();
  } catch (error) {
    showError(`${error.message}`);
    throw error;
  }
});
