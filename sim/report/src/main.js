// The session report page: reads the session data, builds the replay and
// the plots, and ties them to the time slider. window.handReport is for the
// browser tests (sim/report/test/): what was built and how to move in time.
import { readSessionData } from './session_data.js';
import { SceneView } from './scene_view.js';
import { makePlots } from './plots.js';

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

function start() {
  let data;
  try {
    const element = document.getElementById('session-data');
    if (element === null) throw new Error('the file ends before its session data (truncated?)');
    data = readSessionData(element.textContent);
  } catch (error) {
    showError(error.message);
    return;
  }
  const { replay } = data;
  const { session } = data;
  document.getElementById('title').textContent =
    `${session.scenario}: ${session.hand} hand, ${session.object}, ${session.mode}`;
  document.getElementById('summary').textContent = data.summary.text;
  const slider = document.getElementById('time');
  const clock = document.getElementById('clock');
  const stateLabel = document.getElementById('state');
  const playButton = document.getElementById('play');
  slider.max = String(replay.t.length - 1);

  const view = new SceneView(document.getElementById('scene'), data);
  let frame = 0;
  const plots = makePlots(document.getElementById('plots'), data, () => replay.t[frame],
    (t) => setFrame(nearestFrame(replay.t, t)));

  function setFrame(index) {
    frame = Math.max(0, Math.min(replay.t.length - 1, index));
    slider.value = String(frame);
    clock.textContent = `${replay.t[frame].toFixed(2)} s`;
    stateLabel.textContent = data.states[replay.state[frame]] ?? '';
    view.setFrame(frame);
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
  window.handReport = {
    ready: true,
    error: null,
    frames: replay.t.length,
    setFrame,
    setTime: (t) => setFrame(nearestFrame(replay.t, t)),
    plots: plots.map(({ title, plot }) => ({
      title,
      series: plot.series.length - 1,
      points: plot.data[0].length,
    })),
    summary: data.summary,
    // The screen rectangle (canvas pixels) around the hand's links now.
    handScreenBox: () => view.handScreenBox(),
    canvasVariance: () => view.canvasVariance(),
    regionGrey: (box) => view.regionGrey(box),
  };
}

window.addEventListener('DOMContentLoaded', () => {
  try {
    start();
  } catch (error) {
    showError(`${error.message}`);
    throw error;
  }
});
