// Builds the report's page template: the report's script (three.js, uPlot
// and web/, bundled by esbuild into one script) and its style sheet inlined
// into template.html. The C++ side (sim/session html_report.cpp) fills the
// one place left, /*__SESSION_DATA__*/, with the session's JSON, so the
// page opens from disk with no network and no server.
//   usage: node build.mjs OUT_FILE.html
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as esbuild from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT_FILE.html');
  process.exit(2);
}
const bundle = await esbuild.build({
  entryPoints: [join(here, 'web/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'inline',
  write: false,
});
const script = bundle.outputFiles[0].text;
const style = readFileSync(join(here, 'node_modules/uplot/dist/uPlot.min.css'), 'utf8') +
  readFileSync(join(here, 'web/report.css'), 'utf8');
// "</script" inside the script would end the element early.
if (/<\/script/i.test(script)) {
  console.error('build.mjs: the bundle contains "</script"');
  process.exit(1);
}
const template = readFileSync(join(here, 'template.html'), 'utf8');
const page = template.replace('/*__REPORT_STYLE__*/', () => style)
  .replace('/*__REPORT_SCRIPT__*/', () => script);
// The C++ writer puts the data where the placeholder is: it must be there
// once, not also inside the script or the style.
if (page.split('/*__SESSION_DATA__*/').length !== 2) {
  console.error('build.mjs: the page must hold the data placeholder exactly once');
  process.exit(1);
}
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, page);
