// Opens an erythro report.html in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core) and checks that it rendered: no script errors or error console messages, the
// page's own ready flag, ink in every plot canvas, and, when the report has shapes, a WebGL view
// that drew the membrane. Saves a screenshot of the whole page.
//   node test/check_report.mjs REPORT.html [--screenshot OUT.png] [--chromium PATH]
// Exit 0: rendered; 1: it did not (each problem printed); 2: bad usage or no browser.
import { chromium } from 'playwright-core';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const v = args[i + 1];
  args.splice(i, 2);
  return v;
};
const screenshot = option('--screenshot', null);
const executablePath = option('--chromium', process.env.CHROMIUM || '/usr/bin/chromium');
if (args.length !== 1) {
  console.error('usage: node test/check_report.mjs REPORT.html [--screenshot OUT.png] [--chromium PATH]');
  process.exit(2);
}
const report = resolve(args[0]);
if (!existsSync(report)) { console.error(`no such report: ${report}`); process.exit(2); }
if (!existsSync(executablePath)) { console.error(`no Chromium at ${executablePath} (apt-get install chromium)`); process.exit(2); }

// Flags: a closed network (no background connections), no GPU, WebGL on SwiftShader (software).
const browser = await chromium.launch({
  executablePath,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const problems = [];
let result = {};
try {
  const page = await browser.newPage({ viewport: { width: 1360, height: 900 } });
  page.on('pageerror', (e) => problems.push(`script error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) problems.push(`network request (a report must be self-contained): ${r.url()}`); });
  await page.goto(pathToFileURL(report).href, { waitUntil: 'load', timeout: 30000 });
  try {
    await page.waitForFunction(() => window.erythroReport && (window.erythroReport.ready || window.erythroReport.errors.length), null, { timeout: 30000 });
  } catch {
    problems.push('the page never set window.erythroReport.ready (its script did not run to the end)');
  }
  result = await page.evaluate(() => {
    const state = window.erythroReport || null;
    const ink = (canvas) => {
      const c = document.createElement('canvas');
      c.width = canvas.width; c.height = canvas.height;
      const g = c.getContext('2d');
      g.fillStyle = '#ffffff'; g.fillRect(0, 0, c.width, c.height);
      g.drawImage(canvas, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 235 || d[i + 1] < 235 || d[i + 2] < 235) n += 1;
      return n / (c.width * c.height);
    };
    const data = JSON.parse(document.getElementById('erythro-report-data')?.textContent || 'null');
    const figures = [...document.querySelectorAll('canvas[data-figure]')].map((c) => ({ name: c.dataset.figure, ink: ink(c) }));
    const view = document.getElementById('view3d-canvas');
    return {
      state,
      expected_figures: data && data.figures ? data.figures.length : 0,
      expects_shapes: !!(data && data.shapes),
      figures,
      view3d_ink: view ? ink(view) : null,
      error_banner: document.querySelector('.error')?.textContent || null,
    };
  });
  if (screenshot) await page.screenshot({ path: screenshot, fullPage: true });
} catch (e) {
  problems.push(`could not check the page: ${e.message}`);
} finally {
  await browser.close();
}

const s = result.state;
if (!s) problems.push('window.erythroReport is missing: the report script did not start');
else {
  if (!s.ready) problems.push(`the report did not finish rendering${s.errors.length ? `: ${s.errors.join('; ')}` : ''}`);
  if (s.figures !== result.expected_figures) problems.push(`${s.figures} of ${result.expected_figures} plots drawn`);
}
if (result.error_banner) problems.push(`the page shows an error: ${result.error_banner}`);
for (const f of result.figures || []) if (!(f.ink > 0.01)) problems.push(`plot "${f.name}" is blank (${(100 * f.ink).toFixed(2)}% ink)`);
if (result.expects_shapes) {
  if (!s || !s.view3d || !s.view3d.rendered) problems.push('the 3D view did not render');
  if (!(result.view3d_ink > 0.01)) problems.push(`the 3D view is blank (${result.view3d_ink === null ? 'no canvas' : `${(100 * result.view3d_ink).toFixed(2)}% ink`})`);
}
console.log(JSON.stringify({ report, ok: problems.length === 0, problems, figures: result.figures, view3d: s ? s.view3d : null, view3d_ink: result.view3d_ink, screenshot }, null, 1));
process.exit(problems.length ? 1 : 0);
