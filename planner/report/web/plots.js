// The plots under the replay (uPlot). The time plots share the replay's time
// axis: a marker follows the slider, and a click on a plot moves the slider
// there. The histograms are of every RT cycle (full rate), with p99 and
// p99.9 marked.
import uPlot from 'uplot';

const kColours = ['#3a6ea5', '#c0392b', '#2fa86b', '#d08a3c', '#7a4fb5', '#5d6d7e'];
const kWidth = 560;
const kHeight = 200;

function timeMarker(getTime) {
  return {
    hooks: {
      draw: [(u) => {
        const t = getTime();
        if (t === null) return;
        const x = u.valToPos(t, 'x', true);
        const { ctx } = u;
        ctx.save();
        ctx.strokeStyle = '#222';
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.moveTo(x, u.bbox.top);
        ctx.lineTo(x, u.bbox.top + u.bbox.height);
        ctx.stroke();
        ctx.restore();
      }],
    },
  };
}

function percentileMarkers(histogram) {
  return {
    hooks: {
      draw: [(u) => {
        const { ctx } = u;
        ctx.save();
        ctx.font = '11px sans-serif';
        [['p99', histogram.p99_us, '#c0392b'], ['p99.9', histogram.p999_us, '#7a4fb5']].forEach(([label, us, colour]) => {
          const x = u.valToPos(us, 'x', true);
          ctx.strokeStyle = colour;
          ctx.fillStyle = colour;
          ctx.setLineDash([4, 3]);
          ctx.beginPath();
          ctx.moveTo(x, u.bbox.top);
          ctx.lineTo(x, u.bbox.top + u.bbox.height);
          ctx.stroke();
          ctx.fillText(`${label} ${us.toFixed(1)} µs`, x + 4, u.bbox.top + (label === 'p99' ? 12 : 26));
        });
        ctx.restore();
      }],
    },
  };
}

function addPlot(parent, title, options, data) {
  const figure = document.createElement('figure');
  figure.className = 'plot';
  figure.dataset.title = title;
  parent.appendChild(figure);
  const plot = new uPlot({ title, width: kWidth, height: kHeight, legend: { live: false }, ...options }, data, figure);
  return { title, plot, figure };
}

function line(label, colour, extra = {}) {
  return { label, stroke: colour, width: 1.5, spanGaps: false, ...extra };
}

// onPick(t): a click on a time plot at time t.
export function makePlots(parent, data, getTime, onPick) {
  const p = data.plots;
  const plots = [];
  const timed = (title, series, values, extra = {}) => {
    const result = addPlot(parent, title, {
      series: [{ label: 't (s)' }, ...series],
      plugins: [timeMarker(getTime)],
      cursor: { drag: { x: false, y: false } },
      ...extra,
      scales: { x: { time: false }, ...(extra.scales ?? {}) },
    }, [p.t, ...values]);
    result.plot.over.addEventListener('click', () => {
      const index = result.plot.cursor.idx;
      if (index !== null && index !== undefined) onPick(p.t[index]);
    });
    plots.push(result);
  };

  const stateNames = data.states;
  timed('interaction state', [line('state', kColours[0], { paths: uPlot.paths.stepped({ align: 1 }) })], [p.state], {
    axes: [{}, {
      splits: () => stateNames.map((_, i) => i),
      values: (u, ticks) => ticks.map((v) => stateNames[v] ?? ''),
      size: 80,
    }],
    scales: { y: { range: [-0.5, stateNames.length - 0.5] } },
  });
  timed('wrist to the selected grasp (m)', [line('distance (m)', kColours[1])], [p.distance_m]);
  const dofSeries = [];
  const dofValues = [];
  data.dof_names.forEach((name, i) => {
    dofSeries.push(line(`${name} measured`, kColours[i % kColours.length]));
    dofSeries.push(line(`${name} setpoint`, kColours[i % kColours.length], { dash: [6, 4], width: 1 }));
    dofValues.push(p.dofs_measured_rad[i], p.dofs_setpoint_rad[i]);
  });
  timed('joint setpoints and measured angles (rad)', dofSeries, dofValues);
  timed('planner: solutions shown and best ε', [
    line('solutions', kColours[0], { scale: 'count', paths: uPlot.paths.stepped({ align: 1 }) }),
    line('best ε', kColours[2], { scale: 'epsilon' }),
  ], [p.solutions, p.best_epsilon], {
    axes: [{}, { scale: 'count' }, { scale: 'epsilon', side: 1, grid: { show: false } }],
  });
  timed('planner: closings per second (over the last 1 s)', [line('closings/s', kColours[3])],
    [p.closings_per_s]);
  // handctl records no bus traffic (its CAN counters are the RT thread's);
  // nor do the hands without a CAN model: say so rather than draw nothing.
  const noCan = p.can_load.every((v) => v === null);
  timed(`CAN bus load (fraction of 1 Mbit/s)${noCan ? ': not recorded in this run' : ''}`,
    [line('load', kColours[4])], [p.can_load]);

  const lockstep = data.session.mode === 'lockstep';
  for (const [name, title] of [
    ['wake_latency', `RT wake-up latency (µs)${lockstep ? ', lockstep: on the simulated clock' : ''}`],
    ['compute', 'RT compute time (µs), every cycle']]) {
    const h = data.histograms[name];
    plots.push(addPlot(parent, title, {
      series: [{ label: 'µs' }, { label: 'cycles', fill: '#3a6ea555', stroke: kColours[0],
        paths: uPlot.paths.bars({ size: [1, Infinity] }), points: { show: false } }],
      scales: { x: { time: false }, y: { distr: 3, range: (u, min, max) => [1, Math.max(10, max * 2)] } },
      plugins: [percentileMarkers(h)],
    }, [h.bins_us, h.counts]));
  }
  return plots;
}

// The plan report's plots: per solution (x = its rank in the planner's
// list, which is ordered by the planner's own criteria, not by ε), its ε,
// wrench-space volume and lift-test verdict; a click picks the solution.
export function makePlanPlots(parent, data, getRank, onPick) {
  const ranks = data.solutions.map((_, i) => i + 1);
  const plots = [];
  const ranked = (title, label, values, extra = {}) => {
    const result = addPlot(parent, title, {
      series: [{ label: 'rank' }, line(label, kColours[plots.length % kColours.length], {
        points: { show: true, size: 6 }, ...extra })],
      plugins: [timeMarker(() => (ranks.length ? getRank() + 1 : null))],
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false } },
    }, [ranks, values]);
    result.plot.over.addEventListener('click', () => {
      const index = result.plot.cursor.idx;
      if (index !== null && index !== undefined) onPick(index);
    });
    plots.push(result);
  };
  ranked('ε of each solution, in the planner\'s order', 'ε', data.solutions.map((s) => s.epsilon));
  ranked('wrench-space volume of each solution', 'volume', data.solutions.map((s) => s.volume));
  ranked('lift test (1 held, 0 dropped)', 'held', data.solutions.map((s) => (s.held === null ? null : Number(s.held))),
    { paths: () => null });
  return plots;
}
