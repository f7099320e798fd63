// Reads and checks the data the C++ writers put into the page: the session
// reports of handsim and handctl (kind "session", sim/session/src/html_report.cpp
// and firmware/src/handctl_report.cpp) and grasp-tool's plan report (kind
// "plan", planner/tool/plan_report.cpp); the formats are described in
// firmware/recording_report.hpp and plan_report.hpp. A
// truncated or corrupted file gives a ReportDataError that names what is
// wrong, which the page shows instead of a blank report.
export const kFormat = 'hand-report';
export const kVersion = 1;

export class ReportDataError extends Error {}

function fail(message) {
  throw new ReportDataError(message);
}

function numbers(value, what, expectedLength) {
  if (!Array.isArray(value)) fail(`${what} is missing or not a list`);
  if (expectedLength !== undefined && value.length !== expectedLength) {
    fail(`${what} has ${value.length} numbers where ${expectedLength} were expected`);
  }
  for (let i = 0; i < value.length; ++i) {
    if (typeof value[i] !== 'number' || !Number.isFinite(value[i])) {
      fail(`${what}[${i}] is not a finite number`);
    }
  }
  return value;
}

// A plotted series: null marks a gap (no grasp selected, no solution yet).
function numbersOrGaps(value, what, expectedLength) {
  if (!Array.isArray(value)) fail(`${what} is missing or not a list`);
  if (value.length !== expectedLength) {
    fail(`${what} has ${value.length} points where ${expectedLength} were expected`);
  }
  for (let i = 0; i < value.length; ++i) {
    if (value[i] !== null && (typeof value[i] !== 'number' || !Number.isFinite(value[i]))) {
      fail(`${what}[${i}] is neither a finite number nor a gap`);
    }
  }
  return value;
}

function mesh(value, what) {
  if (typeof value !== 'object' || value === null) fail(`${what} is missing`);
  const positions = numbers(value.positions, `${what}.positions`);
  const indices = numbers(value.indices, `${what}.indices`);
  if (positions.length % 3 !== 0) fail(`${what}.positions is not a list of 3-D points`);
  if (indices.length % 3 !== 0) fail(`${what}.indices is not a list of triangles`);
  const vertexCount = positions.length / 3;
  for (let i = 0; i < indices.length; ++i) {
    if (!Number.isInteger(indices[i]) || indices[i] < 0 || indices[i] >= vertexCount) {
      fail(`${what}.indices[${i}] is not a vertex of the mesh`);
    }
  }
  return value;
}

function seriesOfLength(plots, name, length) {
  return numbersOrGaps(plots[name], `plots.${name}`, length);
}

function checkPlan(data, linkCount) {
  numbers(data.start?.links, 'start.links', linkCount * 7);
  const solutions = data.solutions;
  if (!Array.isArray(solutions)) fail('solutions is missing');
  solutions.forEach((s, i) => {
    numbers(s.links, `solutions[${i}].links`, linkCount * 7);
    numbers(s.pregrasp_links, `solutions[${i}].pregrasp_links`, linkCount * 7);
    numbers([s.epsilon], `solutions[${i}].epsilon`);
    if (s.volume !== null) numbers([s.volume], `solutions[${i}].volume`);
    if (s.held !== null && typeof s.held !== 'boolean') fail(`solutions[${i}].held is neither true, false nor null`);
    if (!Array.isArray(s.contacts)) fail(`solutions[${i}].contacts is missing`);
    s.contacts.forEach((c, k) => {
      numbers(c.position_m, `solutions[${i}].contacts[${k}].position_m`, 3);
      numbers(c.normal, `solutions[${i}].contacts[${k}].normal`, 3);
      numbers([c.friction], `solutions[${i}].contacts[${k}].friction`);
    });
  });
  return data;
}

// text: the content of the page's session-data element.
export function readReportData(text) {
  // Spelled in two pieces: the page's one placeholder is the data's place.
  if (text.includes(['/*__SESSION', '_DATA__*/'].join(''))) {
    fail('this page is the report template: it holds no session data');
  }
  let data;
  try {
    data = JSON.parse(text);
  } catch (error) {
    fail(`the session data is not valid JSON (a truncated or damaged file?): ${error.message}`);
  }
  if (typeof data !== 'object' || data === null) fail('the session data is not an object');
  if (data.format !== kFormat) fail(`the session data's format is "${data.format}", not "${kFormat}"`);
  if (data.version !== kVersion) fail(`the session data is version ${data.version}; this page reads ${kVersion}`);
  if (typeof data.summary?.text !== 'string') fail('summary.text is missing');
  for (const key of ['scenario', 'hand', 'object', 'mode']) {
    if (typeof data.session?.[key] !== 'string') fail(`session.${key} is missing`);
  }
  const program = data.session.program ?? 'handsim';
  if (!['handsim', 'handctl'].includes(program)) fail(`session.program is "${program}", neither "handsim" nor "handctl"`);

  const scene = data.scene ?? fail('scene is missing');
  mesh(scene.object, 'scene.object');
  (scene.obstacles ?? fail('scene.obstacles is missing')).forEach((o, i) => mesh(o, `scene.obstacles[${i}]`));
  const links = scene.links ?? fail('scene.links is missing');
  if (!Array.isArray(links) || links.length === 0) fail('scene.links has no hand link');
  links.forEach((l, i) => mesh(l, `scene.links[${i}]`));
  if (data.kind === 'plan') return checkPlan(data, links.length);
  if (data.kind !== 'session') fail(`the report's kind is "${data.kind}", neither "session" nor "plan"`);

  const replay = data.replay ?? fail('replay is missing');
  const t = numbers(replay.t, 'replay.t');
  if (t.length === 0) fail('replay.t has no frame');
  const frames = t.length;
  numbers(replay.wrist, 'replay.wrist', frames * 3);
  numbers(replay.links, 'replay.links', frames * links.length * 7);
  numbers(replay.state, 'replay.state', frames);
  const ghosts = replay.ghosts;
  if (!Array.isArray(ghosts) || ghosts.length !== frames) fail('replay.ghosts does not have one entry per frame');
  const solutions = data.solutions ?? fail('solutions is missing');
  solutions.forEach((s, i) => numbers(s.links, `solutions[${i}].links`, links.length * 7));
  ghosts.forEach((list, i) => {
    if (!Array.isArray(list) || list.some((g) => !Number.isInteger(g) || g < 0 || g >= solutions.length)) {
      fail(`replay.ghosts[${i}] names a solution that is not in the file`);
    }
  });
  if (!Array.isArray(data.states) || data.states.length === 0) fail('states is missing');

  const plots = data.plots ?? fail('plots is missing');
  const points = numbers(plots.t, 'plots.t').length;
  for (const name of ['state', 'distance_m', 'solutions', 'best_epsilon', 'closings_per_s', 'can_load']) {
    seriesOfLength(plots, name, points);
  }
  for (const name of ['dofs_measured_rad', 'dofs_setpoint_rad']) {
    if (!Array.isArray(plots[name])) fail(`plots.${name} is missing`);
    plots[name].forEach((s, i) => numbersOrGaps(s, `plots.${name}[${i}]`, points));
  }
  for (const name of ['wake_latency', 'compute']) {
    const h = data.histograms?.[name] ?? fail(`histograms.${name} is missing`);
    numbers(h.bins_us, `histograms.${name}.bins_us`);
    numbers(h.counts, `histograms.${name}.counts`, h.bins_us.length);
  }
  return data;
}
