// Opens vrpc reports (file://) in headless Chromium, checks that they load
// with no console error, no page error and no network request, that the
// expected elements are there and drawn, that the page's script works
// (hover highlighting, layer toggles), and takes screenshots.
//
// Usage: node check.mjs SCREENSHOT_DIR KIND:NAME:DIR [KIND:NAME:DIR ...]
//   KIND is "bundle" or "run"; NAME names the screenshots (NAME.png for the whole
//   page, NAME-SECTION.png for its main sections).
// Environment: CHROMIUM (default /usr/bin/chromium).
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [shotDir, ...reports] = process.argv.slice(2);
if (!shotDir || reports.length === 0) {
  console.error('usage: node check.mjs SCREENSHOT_DIR KIND:NAME:DIR...');
  process.exit(2);
}
mkdirSync(shotDir, { recursive: true });

// What every report of a kind must contain (CSS selectors).
const expected = {
  bundle: ['svg#map', '#map .overlay', 'polyline#lasso-prefix', 'polyline#lasso-suffix',
           '#map g.subgoal', '#map g.target', 'svg#automaton', '#automaton g.node.accepting',
           '#automaton g.edge', 'svg#plot-time', 'svg#plot-iterations', '#subgoal-table tr[data-subgoal]',
           '#statistics table', '#mission-text'],
  run: ['svg#run-map', 'polyline.trajectory', '#run-map g.decision', 'svg#run-automaton',
        '#run-automaton g.node.visited', 'svg#timeline', '#timeline .lane-nba rect',
        '#timeline .lane-gait rect', '#event-table tr', '#outcome'],
};

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
});
let failures = 0;
const fail = (name, msg) => { failures++; console.error(`FAIL ${name}: ${msg}`); };

for (const spec of reports) {
  const [kind, name, dir] = spec.split(':');
  const t0 = Date.now();
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  page.on('request', (r) => { if (!r.url().startsWith('file://')) problems.push(`network request: ${r.url()}`); });
  const url = pathToFileURL(resolve(dir, 'index.html')).href;
  await page.goto(url, { waitUntil: 'load' });
  for (const sel of expected[kind]) {
    const n = await page.locator(sel).count();
    if (n === 0) { fail(name, `no element matches ${sel}`); continue; }
    const box = await page.locator(sel).first().boundingBox();
    if (!box || box.width <= 0 || box.height <= 0) fail(name, `${sel} is not drawn (no box)`);
  }
  // Every <svg> on the page parsed and has a size (a broken inline SVG collapses).
  const svgs = await page.$$eval('svg', (els) => els.map((e) => [e.id, e.getBoundingClientRect().width]));
  for (const [id, w] of svgs) if (!(w > 0)) fail(name, `svg ${id || '(no id)'} has no width`);
  if (kind === 'bundle') {
    // Hovering a subgoal row highlights its marker; unticking "lasso" hides the lasso.
    await page.hover('#subgoal-table tr[data-subgoal="0"]');
    const hl = await page.$eval('#subgoal-0', (e) => e.classList.contains('hl'));
    if (!hl) fail(name, 'hovering subgoal 0 does not highlight its marker');
    await page.mouse.move(0, 0);
    await page.uncheck('input[data-layer="lasso"]');
    if (await page.locator('#lasso-prefix').isVisible()) fail(name, 'the lasso layer toggle does not hide it');
    await page.check('input[data-layer="lasso"]');
  }
  if (kind === 'run') {
    // Hovering a decision's event row highlights its marker on the map.
    await page.hover('#event-table tr[data-subgoal="d0"]');
    if (!(await page.$eval('#decision-0', (e) => e.classList.contains('hl'))))
      fail(name, 'hovering the first decision row does not highlight its marker');
    await page.mouse.move(0, 0);
  }
  for (const p of problems) fail(name, p);
  await page.screenshot({ path: resolve(shotDir, `${name}.png`), fullPage: true });
  // One picture per main section: NAME-SECTION.png.
  const sections = kind === 'bundle'
    ? { 'map-section': 'map', 'automaton-section': 'automaton', convergence: 'convergence' }
    : { 'run-map-section': 'map', 'run-automaton-section': 'automaton', 'timeline-section': 'timeline' };
  for (const [id, short] of Object.entries(sections)) {
    if (await page.locator(`#${id}`).count())
      await page.locator(`#${id}`).screenshot({ path: resolve(shotDir, `${name}-${short}.png`) });
  }
  console.log(`ok ${name} (${kind}): ${expected[kind].length} selectors, ${svgs.length} svgs, ` +
              `${problems.length} problems, ${Date.now() - t0} ms; screenshots in ${shotDir}`);
  await page.close();
}
await browser.close();
process.exit(failures ? 1 : 0);
