// Browser test of `omnisteer report` (CTest label `browser`): real runs of the tool, their
// reports opened in Debian's Chromium driven by playwright-core (from web/node_modules, see
// web/package.json), and the PNG export.
//
//   node tests/browser/report_test.mjs --cli build/ci/apps/omnisteer/omnisteer --work DIR
//
// Asserts: the page loads with no console error, no page error and no network request; every
// expected figure exists and each trace holds exactly the embedded data (lengths equal to the
// data's, values finite); moving the time slider puts the robot marker at the pose of that time
// read back from timeseries.csv; zooming one time axis zooms the others; an overlay of two runs
// has both; a design-study run gets its own figure set; a 60 s run at 1 kHz is thinned for
// display to the announced lengths; a run with the fastest speed profile has its figure (given,
// fastest coloured by the binding limit with one legend entry per limit, max-velocity curve, the
// times), a run on the given speeds has none; the limits from run.json drawn where they apply
// (±60 N m on the steering torques, the motor's torque–speed envelope per wheel over its speed
// on the drive torques, ±0.5 g on a_y, the ±135° stops on every steering panel, the cone lines
// on the path), the verdict's thresholds beside the values, four distinct wheel colours the same
// in every figure, one dash per quantity with legend keys saying each once, each overlaid run its
// own colours; --png writes valid PNG images; bad or missing
// files fail with exit 2 and a message naming the file. The report of a sweep results folder (a small real sweep):
// no console error, one table row per row of results.csv with the failed runs marked, the scatter
// plot's points are the runs with numbers on both axes, coloured by the other varied key, a
// click on a point shows its row (#run-N), every row has its anchor and its rerun command (whose
// export works), the page opened at #run-N shows that row, the x drop-down changes what is
// plotted, a click on a column sorts the table, its --png writes scatter.png; a sweep folder mixed with a
// run folder is exit 2. Load times are printed, not asserted.

import {execFileSync, spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {createRequire} from 'node:module';
import {fileURLToPath, pathToFileURL} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..', '..');

function option(name, fallback) {
  const i = process.argv.indexOf(name);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}
const cli = path.resolve(option('--cli', path.join(root, 'build/default/apps/omnisteer/omnisteer')));
const work = path.resolve(option('--work', path.join(root, 'build/report_browser_test')));
const chromiumPath = option('--chromium', process.env.OMNISTEER_CHROMIUM || '/usr/bin/chromium');

let failures = 0;
function check(condition, what) {
  if (!condition) {
    failures += 1;
    console.error('FAIL: ' + what);
  }
}
function near(a, b, tol, what) {
  check(Number.isFinite(a) && Number.isFinite(b) && Math.abs(a - b) <= tol,
    what + ': ' + a + ' vs ' + b + ' (tolerance ' + tol + ')');
}
function fatal(message) {
  console.error('FAIL: ' + message);
  process.exit(1);
}

if (!fs.existsSync(cli)) fatal('the omnisteer tool ' + cli + ' does not exist (build it first)');
if (!fs.existsSync(chromiumPath)) {
  fatal('Chromium not found at ' + chromiumPath + ' (Debian: apt-get install chromium; ' +
    'scripts/install-deps does)');
}
let playwright;
try {
  playwright = createRequire(path.join(root, 'web', 'package.json'))('playwright-core');
} catch (e) {
  fatal('playwright-core not found in web/node_modules (run `npm ci` in web/; ' +
    'scripts/install-deps does): ' + e.message);
}

fs.rmSync(work, {recursive: true, force: true});
fs.mkdirSync(work, {recursive: true});

function omnisteer(args, expectCode = 0) {
  const started = Date.now();
  const r = spawnSync(cli, args, {cwd: root, encoding: 'utf8'});
  const ms = Date.now() - started;
  const output = (r.stdout || '') + (r.stderr || '');
  if (r.status !== expectCode) {
    fatal('omnisteer ' + args.join(' ') + ' exited ' + r.status + ', expected ' + expectCode +
      '\n' + output);
  }
  return {output, ms};
}

// timeseries.csv as rows of numbers (header separately)
function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = lines[0].split(',').map((h) => h.replace(/\[.*\]$/, ''));
  return {header, rows: lines.slice(1).map((l) => l.split(',').map(Number))};
}

// ------------------------------------------------------------------ runs and reports
const iso = path.join(work, 'iso3888_2_robot');
omnisteer(['run', '-q', '-o', iso, '--report']);
check(fs.existsSync(path.join(iso, 'report.html')), 'run --report writes DIR/report.html');
for (const f of ['run.json', 'reference.csv']) check(fs.existsSync(path.join(iso, f)), 'run writes ' + f);
const pngDir = path.join(work, 'png');
const isoReport = omnisteer(['report', iso, '--png', pngDir]);
console.log('report of the default run: ' + isoReport.output.split('\n')[0]);

// the fastest speed profile (trajectory.speed_profile: fastest): speed_profile.csv and its figure
const fastest = path.join(work, 'clothoid_fastest');
omnisteer(['run', '-q', '-o', fastest, 'scenarios/thesis/clothoid.yaml', '--set',
  'trajectory.speed_profile=fastest', '--report']);
check(fs.existsSync(path.join(fastest, 'speed_profile.csv')), 'a fastest run writes speed_profile.csv');
const fastestPng = path.join(work, 'fastest_png');
omnisteer(['report', fastest, '--png', fastestPng]);

const design = path.join(work, 'full_acceleration');
omnisteer(['run', '-q', 'scenarios/design/full_acceleration.yaml', '-o', design, '--report']);

const overlay = path.join(work, 'overlay.html');
omnisteer(['report', iso, design, '-o', overlay]);

// the lane change with a drive motor lost at 5 s: caught, a controlled stop (exit 3)
const faultYaml = path.join(work, 'iso3888_2_drive_lost.yaml');
fs.writeFileSync(faultYaml, fs.readFileSync(path.join(root, 'scenarios/thesis/iso3888_2_robot.yaml'),
  'utf8').replace(/^name: .*$/m, 'name: iso3888_2_drive_lost') +
  'faults:\n  - {type: drive_motor_lost, wheel: 1, at_s: 5.0}\n');
const faulted = path.join(work, 'drive_lost');
omnisteer(['run', '-q', faultYaml, '-o', faulted, '--report'], 3);

// a 60 s run at 1 kHz: the design study's vehicle on a constant steer, every plant step written
const largeYaml = path.join(work, 'large_60s_1khz.yaml');
fs.writeFileSync(largeYaml, [
  'name: large_60s_1khz', 'duration: 60', 'plant_step: 0.001', 'output_step: 0.001',
  'initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 20}',
  'inputs:', '  drive: {type: speed_servo, speed_kmh: 20}',
  '  steer: {layout: front_ackermann, angle_deg: {type: sine, amplitude: 5, period: 8}}', ''].join('\n'));
const large = path.join(work, 'large');
omnisteer(['run', '-q', largeYaml, '-o', large]);
const largeReport = omnisteer(['report', large]);
console.log('report of a 60 s run at 1 kHz: ' + largeReport.output.split('\n')[0]);

// a small sweep (12 runs of a short straight, 3 rejected variants) and its report
const sweepDir = path.join(work, 'sweep_small');
omnisteer(['sweep', 'tests/integration/sweeps/small.yaml', '-q', '--jobs', '2', '-o', sweepDir]);
const sweepPng = path.join(work, 'sweep_png');
const sweepReport = omnisteer(['report', sweepDir, '--png', sweepPng]);
console.log('report of a sweep: ' + sweepReport.output.split('\n')[0]);
{
  const r = omnisteer(['report', sweepDir, iso, '-o', path.join(work, 'mixed.html')], 2);
  check(/is a sweep results folder .* is a run folder/.test(r.output),
    'a sweep folder mixed with a run folder is refused: ' + r.output);
}

// RFC 4180 rows of results.csv (a reason may hold quoted commas)
function readResults(file) {
  const text = fs.readFileSync(file, 'utf8');
  const rows = [];
  let row = [], cell = '', quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { cell += '"'; ++i; } else if (c === '"') quoted = false;
      else cell += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(cell); cell = ''; }
    else if (c === '\n') { row.push(cell); rows.push(row); row = []; cell = ''; }
    else cell += c;
  }
  if (cell !== '' || row.length > 0) { row.push(cell); rows.push(row); }
  return {header: rows[0], rows: rows.slice(1)};
}

// ------------------------------------------------------------------ bad folders: exit 2
{
  const empty = path.join(work, 'empty');
  fs.mkdirSync(empty);
  const r = omnisteer(['report', empty], 2);
  check(/summary\.json: missing/.test(r.output), 'a folder without summary.json is named: ' + r.output);
  const bad = path.join(work, 'bad');
  fs.cpSync(iso, bad, {recursive: true});
  fs.rmSync(path.join(bad, 'report.html'));
  const lines = fs.readFileSync(path.join(bad, 'timeseries.csv'), 'utf8').split('\n');
  lines[5] = lines[5].replace(/^([^,]*),([^,]*)/, '$1,12..5');
  fs.writeFileSync(path.join(bad, 'timeseries.csv'), lines.join('\n'));
  // an edited file is not the run's any more: summary.json lists its size and hash
  const edited = omnisteer(['report', bad], 2);
  check(/timeseries\.csv: \d+ bytes .*but summary\.json of run \S+ lists/.test(edited.output),
    'an edited time series is refused as another run\'s: ' + edited.output);
  // without the list (a folder written by hand or by an earlier version) the reader says where
  const summaryPath = path.join(bad, 'summary.json');
  const summary = JSON.parse(fs.readFileSync(summaryPath, 'utf8'));
  delete summary.files;
  fs.writeFileSync(summaryPath, JSON.stringify(summary, null, 2));
  const b = omnisteer(['report', bad], 2);
  check(/timeseries\.csv:6:\d+: .*'12\.\.5' is not a number/.test(b.output),
    'a bad number names file, line and column: ' + b.output);
  check(!fs.existsSync(path.join(bad, 'report.html')), 'a failed report writes no file');
  fs.rmSync(path.join(bad, 'timeseries.csv'));
  const m = omnisteer(['report', bad], 2);
  check(/timeseries\.csv: missing/.test(m.output), 'a missing timeseries.csv is named: ' + m.output);
}

// ------------------------------------------------------------------ the browser
const browser = await playwright.chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

async function openReport(file, hash = '') {
  const page = await browser.newPage({viewport: {width: 1400, height: 900}});
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push('console: ' + m.text()); });
  page.on('pageerror', (e) => problems.push('page error: ' + e.message));
  page.on('request', (r) => {
    if (!r.url().startsWith('file://') && !r.url().startsWith('data:')) {
      problems.push('network request: ' + r.url());
    }
  });
  const started = Date.now();
  await page.goto(pathToFileURL(file).href + hash, {waitUntil: 'load'});
  await page.waitForFunction(() => window.omnisteerReport && window.omnisteerReport.ready,
    null, {timeout: 60000});
  const loadMs = Date.now() - started;
  const times = await page.evaluate(() => ({render: window.omnisteerReport.renderMs,
    first: window.omnisteerReport.firstViewMs,
    ready: window.omnisteerReport.readyMs,
    script: performance.getEntriesByType('navigation')[0].domInteractive}));
  return {page, problems, loadMs, renderMs: times.render, readyMs: times.ready,
    firstMs: times.first};
}

// every figure: its div, non-empty traces of exactly the embedded length
async function checkFigures(page, expected, label) {
  const info = await page.evaluate(() => {
    const r = window.omnisteerReport;
    return {
      ids: r.figureIds(),
      points: r.data.runs.map((run) => run.series.points),
      tLengths: r.data.runs.map((run) => run.series.t.length),
      frames: r.data.runs.map((run) => (run.frames ? run.frames.row.length : 0)),
      profilePoints: r.data.runs.map((run) => (run.speed_profile ? run.speed_profile.s.length : 0)),
      channelLengths: r.data.runs.map((run) => run.series.channels.map((c) => c.y.length)),
      figures: r.figures.map((f) => {
        const div = document.getElementById('fig-' + f.id);
        return {
          id: f.id, kind: f.kind, listed: f.traces.length, exists: !!div,
          traces: div && div.data ? div.data.filter((t) => t.meta && t.meta.channel &&
            !String(t.meta.channel).startsWith('robot')).map((t) => ({
            run: t.meta.run, channel: t.meta.channel, x: t.x.length, y: t.y.length,
            finite: t.y.filter((v) => Number.isFinite(v)).length,
          })) : [],
        };
      }),
    };
  });
  check(JSON.stringify(info.ids) === JSON.stringify(expected),
    label + ': figures ' + JSON.stringify(info.ids) + ', expected ' + JSON.stringify(expected));
  info.channelLengths.forEach((lengths, r) => {
    check(info.tLengths[r] === info.points[r], label + ': time base has the announced length');
    check(lengths.every((n) => n === info.points[r]), label + ': every channel has ' +
      info.points[r] + ' points');
  });
  for (const f of info.figures) {
    check(f.exists, label + ': figure ' + f.id + ' has its div');
    check(f.traces.length > 0, label + ': figure ' + f.id + ' has traces');
    if (f.kind !== 'path') check(f.traces.length === f.listed, label + ': ' + f.id + ' lists its traces');
    for (const t of f.traces) {
      // the speed profile: over its own grid (the coloured pieces are checked on their own)
      const profile = String(t.channel).startsWith('speed_profile');
      const want = t.channel === 'path' ? info.frames[t.run]
        : t.channel === 'reference' || t.channel === 'speed_profile.v' ? t.x
          : profile ? info.profilePoints[t.run] : info.points[t.run];
      check(t.x === want && t.y === want && t.x > 0, label + ': ' + f.id + '/' + t.channel +
        ' has ' + t.x + '/' + t.y + ' points, expected ' + want);
      check(t.finite > 0, label + ': ' + f.id + '/' + t.channel + ' is not empty');
    }
  }
  return info;
}

// what a figure draws besides its channels: the limits (meta.limit), the legend's keys
// (meta.legend) and, per wheel channel, the colour and dash of its line
async function figureLines(page, id) {
  return page.evaluate((fid) => {
    const div = document.getElementById('fig-' + fid);
    return div ? div.data.map((t) => ({name: t.name, meta: t.meta || {}, colour: t.line && t.line.color,
      dash: t.line && t.line.dash, yaxis: t.yaxis || 'y', showlegend: t.showlegend !== false,
      x: t.x, y: t.y})) : [];
  }, id);
}
const limitsOf = (lines, kind) => lines.filter((l) => l.meta.limit === kind);
// the horizontal lines of a limit trace: its distinct y values
const levels = (l) => [...new Set(l.y.filter((v) => v !== null))].sort((a, b) => a - b);
const wheelNames = ['fl', 'fr', 'rl', 'rr'];
// the colour of each wheel's trace of `channel` ({w} for the wheel) in `lines`
function wheelColours(lines, channel, run = 0) {
  return wheelNames.map((w) => {
    const l = lines.find((x) => x.meta.channel === channel.replace('{w}', w) && x.meta.run === run);
    return l ? l.colour : null;
  });
}
const distinct = (list) => list.every((c) => c) && new Set(list).size === list.length;
// the largest torque at the wheel of the motor of run.json at wheel rate w (plant::MotorTorqueLimit)
function motorLimitAt(m, w, regenerating) {
  const a = Math.abs(w);
  const t = a <= m.base_wheel_speed_rads ? m.peak_torque_nm
    : a <= m.max_wheel_speed_rads ? m.peak_torque_nm * m.base_wheel_speed_rads / a : 0;
  return t * m.gear_ratio * (regenerating ? 1 / m.gear_efficiency : m.gear_efficiency);
}

const closedFigures = ['path', 'deviation', 'speed', 'body_angle', 'steering', 'wheel_speed',
  'torques', 'wheel_loads', 'slip', 'accelerations'];
const openFigures = ['path', 'speed', 'wheel_loads', 'slip', 'accelerations', 'steering_torque',
  'drive_torque'];

// ---- the default closed-loop run
{
  const {page, problems, loadMs, renderMs, readyMs, firstMs} =
    await openReport(path.join(iso, 'report.html'));
  console.log('default run: first view ' + Math.round(firstMs) + ' ms, every figure drawn ' +
    Math.round(readyMs) + ' ms after the ' +
    'navigation started (drawing ' + Math.round(renderMs) + ' ms; ' + loadMs + ' ms as seen by the test)');
  const info = await checkFigures(page, closedFigures, 'default run');
  const csv = readCsv(path.join(iso, 'timeseries.csv'));
  check(info.points[0] === csv.rows.length, 'a short run is shown unthinned (' + info.points[0] +
    ' points, ' + csv.rows.length + ' rows)');
  check(await page.locator('#verdict-table tr[data-key="cones_hit"]').count() === 1,
    'the verdict table shows cones_hit');
  check(await page.locator('#verdict-table tr[data-key="termination"] td.good').count() === 1,
    'the verdict marks the goal as reached');
  check(await page.locator('#no-events, #events-table').count() === 1, 'monitor events are listed');
  check(await page.locator('#fig-speed_profile').count() === 0 &&
    await page.locator('#profile-section').isHidden(),
  'a run on the given speeds has no speed-profile figure');

  // the slider moves the robot to the pose of the chosen time
  const description = JSON.parse(fs.readFileSync(path.join(iso, 'run.json'), 'utf8'));
  const front = description.vehicle.footprint.front_m;
  const col = (n) => csv.header.indexOf(n);
  const duration = csv.rows[csv.rows.length - 1][0];
  for (const fraction of [0.37, 0.81]) {
    const t = fraction * duration;
    await page.evaluate((v) => {
      const s = document.getElementById('time-slider');
      s.value = String(v);
      s.dispatchEvent(new Event('input'));
    }, t);
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() =>
      requestAnimationFrame(done))));
    const got = await page.evaluate(() => {
      const div = document.getElementById('fig-path');
      const find = (c) => div.data.find((tr) => tr.meta && tr.meta.channel === c);
      const cog = find('robot_cog'), edge = find('robot_front');
      const cursors = [...document.querySelectorAll('[data-kind="time"]')].map((d) =>
        (d.layout.shapes || []).filter((s) => s.name === 'cursor').map((s) => s.x0)[0]);
      return {x: cog.x[0], y: cog.y[0], fx: [edge.x[0], edge.x[1]], fy: [edge.y[0], edge.y[1]],
        cursors, readout: document.getElementById('time-readout').textContent};
    });
    // the row shown: the last sample at or before t
    let row = 0;
    while (row + 1 < csv.rows.length && csv.rows[row + 1][0] <= t) ++row;
    const r = csv.rows[row];
    const yaw = r[col('yaw')];
    near(got.x, r[col('x')], 1e-5, 'robot x at t = ' + t.toFixed(3));
    near(got.y, r[col('y')], 1e-5, 'robot y at t = ' + t.toFixed(3));
    const mx = 0.5 * (got.fx[0] + got.fx[1]), my = 0.5 * (got.fy[0] + got.fy[1]);
    near(Math.atan2(my - got.y, mx - got.x), Math.atan2(Math.sin(yaw), Math.cos(yaw)), 1e-4,
      'robot heading (front edge) at t = ' + t.toFixed(3));
    near(Math.hypot(mx - got.x, my - got.y), front, 1e-4, 'front edge ahead of the CoG');
    check(got.cursors.length === closedFigures.length - 1 && got.cursors.every((c) =>
      Math.abs(c - t) < 1e-9), 'every time plot has its cursor at t: ' + JSON.stringify(got.cursors));
    check(got.readout === 't = ' + t.toFixed(3) + ' s', 'time readout: ' + got.readout);
  }
  // ---- limits drawn where they apply, from run.json
  const limits = description.limits;
  check(limits && limits.steering_torque_nm && limits.steering_torque_nm.max === 60 &&
    limits.steering_torque_nm.min === -60 && limits.lateral_acceleration_g === 0.5,
  'run.json holds the steering torque limits and the lateral limit: ' + JSON.stringify(limits));
  const torques = await figureLines(page, 'torques');
  const steerLimit = limitsOf(torques, 'steer_torque');
  check(steerLimit.length === 1 && steerLimit[0].yaxis === 'y' &&
    JSON.stringify(levels(steerLimit[0])) === JSON.stringify([-60, 60]),
  'the steering-torque panel draws ±60 N m: ' + JSON.stringify(steerLimit.map(levels)));
  const motor = limitsOf(torques, 'motor');
  check(motor.length === 4 && motor.every((l) => l.yaxis === 'y2') &&
    JSON.stringify(motor.map((l) => l.meta.wheel)) === JSON.stringify(wheelNames),
  'the drive-torque panel draws the motor limit of each wheel: ' + motor.map((l) => l.meta.wheel));
  {
    // the envelope over the wheel's speed at each row: T(Ω)·gear·η driving, ·gear/η braking
    const m = description.vehicle.motor;
    let worst = 0;
    motor.forEach((l, k) => {
      const omega = col('omega_' + wheelNames[k]);
      const n = csv.rows.length;
      check(l.x.length === 2 * n + 1 && l.x[n] === null, 'the motor limit ' + wheelNames[k] +
        ' has an upper and a lower line over every row');
      for (let i = 0; i < n; ++i) {
        const w = csv.rows[i][omega];
        // beyond the top speed the line holds the top speed's value
        const held = Math.max(-m.max_wheel_speed_rads, Math.min(m.max_wheel_speed_rads, w));
        worst = Math.max(worst, Math.abs(l.y[i] - motorLimitAt(m, held, w < -1e-6)),
          Math.abs(l.y[n + 1 + i] + motorLimitAt(m, held, w > 1e-6)));
      }
    });
    check(motor.length === 4 && worst < 1e-3 * m.peak_torque_nm * m.gear_ratio,
      'the motor limit follows the torque–speed envelope at each wheel speed (worst ' + worst + ' N m)');
    // at the start every wheel turns forwards below the base speed: the peak, · gear · η
    // driving, · gear / η braking
    const n = csv.rows.length;
    check(csv.rows[0][col('omega_fl')] > 1 && csv.rows[0][col('omega_fl')] < m.base_wheel_speed_rads &&
      motor.length === 4 &&
      Math.abs(motor[0].y[0] - m.peak_torque_nm * m.gear_ratio * m.gear_efficiency) < 1e-9 &&
      Math.abs(motor[0].y[n + 1] + m.peak_torque_nm * m.gear_ratio / m.gear_efficiency) < 1e-9,
    'below the base speed the limit is the peak torque · gear · η (driving), / η (braking): ' +
      (motor[0] && [motor[0].y[0], motor[0].y[n + 1]]));
  }
  const lateral = limitsOf(await figureLines(page, 'accelerations'), 'lateral');
  const g = description.vehicle.gravity_mps2;
  check(lateral.length === 1 && lateral[0].yaxis === 'y2' && levels(lateral[0]).length === 2 &&
    Math.abs(levels(lateral[0])[1] - 0.5 * g) < 1e-12 && Math.abs(levels(lateral[0])[0] + 0.5 * g) < 1e-12,
  'the a_y panel draws ±0.5 g: ' + JSON.stringify(lateral.map(levels)));
  const steering = await figureLines(page, 'steering');
  const stops = limitsOf(steering, 'steer_stops');
  check(stops.length === 4 && JSON.stringify(stops.map((l) => l.yaxis)) ===
    JSON.stringify(['y', 'y2', 'y3', 'y4']) && stops.every((l) =>
    JSON.stringify(levels(l).map((v) => Math.round(v * 1e9) / 1e9)) === '[-135,135]'),
  'every wheel\'s steering panel draws its stops at ±135°: ' + JSON.stringify(stops.map(levels)));
  const pathLines = await page.evaluate(() => document.getElementById('fig-path').data
    .filter((t) => t.meta && t.meta.limit === 'cones').map((t) => t.x.filter((v) => v !== null).length));
  check(pathLines.length === 1 && pathLines[0] === 4 * description.track.lanes.length,
    'the path draws the cone lines of every lane: ' + JSON.stringify(pathLines));

  // ---- one colour per wheel, the same in every figure; one dash per quantity
  const steerColours = wheelColours(torques, 'steer_torque_{w}');
  check(distinct(steerColours), 'the four wheels\' steering torques have four colours: ' + steerColours);
  check(JSON.stringify(wheelColours(torques, 'drive_restoring_{w}')) === JSON.stringify(steerColours) &&
    JSON.stringify(wheelColours(steering, 'delta_{w}')) === JSON.stringify(steerColours) &&
    JSON.stringify(wheelColours(steering, 'delta_target_{w}')) === JSON.stringify(steerColours) &&
    JSON.stringify(wheelColours(await figureLines(page, 'wheel_loads'), 'fz_{w}')) ===
      JSON.stringify(steerColours),
  'a wheel has its colour in every figure');
  const dashOf = (lines, channel) => [...new Set(lines.filter((l) => wheelNames.some((w) =>
    l.meta.channel === channel.replace('{w}', w))).map((l) => l.dash))];
  check(JSON.stringify(dashOf(torques, 'steer_torque_{w}')) === '["solid"]' &&
    JSON.stringify(dashOf(torques, 'steer_restoring_{w}')) === '["dot"]' &&
    JSON.stringify(dashOf(steering, 'delta_target_{w}')) === '["dash"]',
  'measured solid, estimates dotted, targets dashed');
  const keys = torques.filter((l) => l.meta.legend);
  check(JSON.stringify(keys.filter((l) => l.meta.legend === 'wheel').map((l) => l.name)) ===
    JSON.stringify(wheelNames) && keys.filter((l) => l.meta.legend === 'wheel').every((l, i) =>
    l.colour === steerColours[i]), 'the legend names each wheel once in its colour: ' +
    keys.map((l) => l.name));
  check(keys.some((l) => l.meta.legend === 'quantity' && l.dash === 'dot') &&
    keys.some((l) => l.meta.legend === 'quantity' && l.dash === 'dashdot'),
  'the legend says once what a dash stands for');
  check(torques.filter((l) => wheelNames.some((w) => l.meta.channel === 'steer_torque_' + w))
    .every((l) => !l.showlegend), 'the wheel traces leave the legend to the keys');

  // ---- the verdict: each metric's threshold beside its value
  const threshold = (key) => page.evaluate((k) => {
    const td = document.querySelector('#verdict-table tr[data-key="' + k + '"] td[data-threshold]');
    return td ? {threshold: td.getAttribute('data-threshold'), text: td.textContent} : null;
  }, key);
  const st = await threshold('max_abs_steering_torque_nm');
  check(st && /≤ 60\b/.test(st.threshold) && st.text.includes(st.threshold),
    'the steering torque shows its limit beside the value: ' + JSON.stringify(st));
  const la = await threshold('max_lateral_acceleration_g');
  check(la && /≤ 0\.5\b/.test(la.threshold), 'the lateral acceleration shows 0.5 g: ' + JSON.stringify(la));
  const dt = await threshold('max_abs_drive_torque_nm');
  check(dt && dt.threshold.includes(String(+(20 * 7 * 0.95).toPrecision(4))),
    'the drive torque shows the motor peak at the wheel: ' + JSON.stringify(dt));
  const ch = await threshold('cones_hit');
  check(ch && ch.threshold === '= 0', 'cones hit shows = 0: ' + JSON.stringify(ch));

  // play moves time forward, pause stops it
  await page.selectOption('#play-speed', '0.25');
  await page.evaluate(() => window.omnisteerReport.setTime(2));
  await page.click('#play-button');
  await page.waitForTimeout(300);
  await page.click('#play-button');
  const paused = await page.evaluate(() => window.omnisteerReport.time());
  await page.waitForTimeout(300);
  const later = await page.evaluate(() => window.omnisteerReport.time());
  check(paused > 2 && paused < duration, 'play advances the time (2 s → ' + paused + ' s)');
  check(later === paused, 'pause holds the time');
  check(await page.textContent('#play-button') === 'Play', 'the button offers Play again');

  // linked time axes
  await page.evaluate(() => Plotly.relayout(document.getElementById('fig-speed'),
    {'xaxis.range': [2, 5]}));
  await page.waitForTimeout(300);
  const ranges = await page.evaluate(() => ['deviation', 'slip', 'torques'].map((id) =>
    document.getElementById('fig-' + id).layout.xaxis.range));
  check(ranges.every((r) => Math.abs(r[0] - 2) < 1e-9 && Math.abs(r[1] - 5) < 1e-9),
    'zooming one time axis zooms the others: ' + JSON.stringify(ranges));
  check(problems.length === 0, 'default run: no console errors or requests: ' + problems.join('; '));
  await page.close();
}

// ---- the fastest speed profile: given, fastest coloured by the binding limit, max-velocity curve
{
  const {page, problems} = await openReport(path.join(fastest, 'report.html'));
  await checkFigures(page, ['path', 'speed_profile'].concat(closedFigures.slice(1)), 'fastest run');
  const got = await page.evaluate(() => {
    const p = window.omnisteerReport.data.runs[0].speed_profile;
    const div = document.getElementById('fig-speed_profile');
    return {p, visible: !document.getElementById('profile-section').hidden,
      summary: (document.getElementById('speed-profile-summary') || {}).textContent || '',
      traces: div ? div.data.map((t) => ({channel: t.meta.channel, limit: t.meta.limit,
        name: t.name, showlegend: t.showlegend !== false, dash: t.line.dash, colour: t.line.color,
        x: t.x, y: t.y})) : []};
  });
  const lines = fs.readFileSync(path.join(fastest, 'speed_profile.csv'), 'utf8').trim().split('\n');
  check(lines[0] === 's,v,v_given,v_max,a,t,limit', 'speed_profile.csv header: ' + lines[0]);
  const rows = lines.slice(1).map((l) => l.split(','));
  const p = got.p;
  check(got.visible && p && p.points === rows.length,
    'the fastest run embeds its profile of ' + rows.length + ' points: ' + (p && p.points));
  // every embedded point is a row of the file (in order), with its limit
  // (s with 8 significant digits, the speeds with 6)
  let row = -1, same = true;
  for (let i = 0; p && i < p.s.length; ++i) {
    ++row;
    while (row < rows.length && Math.abs(Number(rows[row][0]) - p.s[i]) > 1e-7 * Math.max(1, p.s[i])) ++row;
    same = same && row < rows.length && p.limit_names[p.limit[i]] === rows[row][6] &&
      Math.abs(Number(rows[row][1]) - p.v[i]) <= 1e-5 * Math.max(1, p.v[i]);
  }
  check(same, 'the embedded profile points are rows of speed_profile.csv with their limit');
  // every change of the limit in the file survives the thinning
  const changes = (limits) => limits.filter((l, i) => i > 0 && l !== limits[i - 1]).length;
  check(p && changes(p.limit.map((k) => p.limit_names[k])) === changes(rows.map((r) => r[6])),
    'every change of the binding limit is kept');
  const byChannel = (c) => got.traces.filter((t) => t.channel === c);
  const given = byChannel('speed_profile.v_given'), vmax = byChannel('speed_profile.v_max');
  const pieces = byChannel('speed_profile.v');
  check(given.length === 1 && given[0].dash === 'dash' && vmax.length === 1 &&
    vmax[0].dash === 'dot', 'v given dashed and v max dotted, once each');
  check(given.length === 1 && JSON.stringify(given[0].y) === JSON.stringify(p.v_given),
    'the given speeds are drawn as embedded');
  // one coloured trace (and legend entry) per limit kind present, each point in its kind's piece
  const kinds = [...new Set(p.limit.map((k) => p.limit_names[k]))].sort();
  check(JSON.stringify(pieces.map((t) => t.limit).sort()) === JSON.stringify(kinds) &&
    pieces.every((t) => t.showlegend && t.dash === 'solid'),
  'one solid legend entry per binding limit present: ' + JSON.stringify(pieces.map((t) => t.name)) +
    ', limits ' + JSON.stringify(kinds));
  check(new Set(pieces.map((t) => t.colour)).size === pieces.length, 'each limit has its colour');
  check(kinds.length >= 2, 'the clothoid run is bound by more than one limit: ' + kinds);
  let covered = true;
  for (let i = 0; p && i < p.s.length; ++i) {
    const piece = pieces.find((t) => t.limit === p.limit_names[p.limit[i]]);
    covered = covered && !!piece && piece.x.some((x, j) => x === p.s[i] && piece.y[j] === p.v[i]);
  }
  check(covered, 'every point of the fastest profile is in the piece of its limit');
  check(/given speeds [\d.]+ s, fastest [\d.]+ s/.test(got.summary) && /binding along/.test(got.summary),
    'the line under the figure gives both times and the shares: ' + got.summary);
  check(problems.length === 0, 'fastest run: no console errors: ' + problems.join('; '));
  await page.close();
}

// ---- an injected fault: marked at its start and its detection in every time figure, and listed
{
  const {page, problems} = await openReport(path.join(faulted, 'report.html'));
  const summary = JSON.parse(fs.readFileSync(path.join(faulted, 'summary.json'), 'utf8'));
  const f = summary.injected_faults[0];
  const marks = await page.evaluate(() => [...document.querySelectorAll('[data-kind=time]')].map(
    (d) => ({fault: (d.layout.shapes || []).filter((s) => s.name === 'fault').map((s) => s.x0),
      detected: (d.layout.shapes || []).filter((s) => s.name === 'detected').map((s) => s.x0),
      labels: (d.layout.annotations || []).map((a) => a.text)})));
  check(marks.length > 0 && marks.every((m) => m.fault.length === 1 && m.fault[0] === f.at_s &&
    m.detected.length === 1 && m.detected[0] === f.detected_at_s),
    'every time figure marks the fault at ' + f.at_s + ' s and its detection at ' +
    f.detected_at_s + ' s: ' + JSON.stringify(marks[0]));
  check(marks.every((m) => m.labels.includes('drive_motor_lost fr') &&
    m.labels.some((l) => l.startsWith('drive_torque_loss (+'))), 'the marks are named');
  const row = await page.evaluate(() => [...document.querySelectorAll('#faults-table tr')]
    .map((tr) => [...tr.children].map((c) => c.textContent)));
  check(row.length === 2 && row[1][0] === 'drive_motor_lost' && row[1][1] === 'fr' &&
    row[1][4] === 'drive_torque_loss', 'the faults table lists the fault: ' + JSON.stringify(row));
  check(problems.length === 0, 'fault report: no console errors: ' + problems.join('; '));
  await page.close();
}

// ---- overlay of a closed-loop and an open-loop run
{
  const {page, problems} = await openReport(overlay);
  const info = await checkFigures(page, closedFigures, 'overlay');
  check(info.points.length === 2, 'the overlay holds both runs');
  const runsInSpeed = await page.evaluate(() => [...new Set(document.getElementById('fig-speed')
    .data.map((t) => t.meta.run))]);
  check(runsInSpeed.length === 2, 'the overlay draws both runs on a time plot');
  const slip = await figureLines(page, 'slip');
  const hue0 = wheelColours(slip, 'kappa_{w}', 0), hue1 = wheelColours(slip, 'kappa_{w}', 1);
  check(distinct(hue0) && distinct(hue1) && hue0.every((c) => !hue1.includes(c)),
    'overlaid runs: each its own colours, the wheels distinct within: ' + hue0 + ' / ' + hue1);
  const robots = await page.evaluate(() => document.getElementById('fig-path').data
    .filter((t) => t.meta && (t.meta.robot === 'outline' || t.meta.channel === 'path' ||
      t.meta.channel === 'robot')).map((t) => ({run: t.meta.run, colour: t.line.color})));
  const runColours = (r) => new Set(robots.filter((x) => x.run === r).map((x) => x.colour));
  check([...runColours(0)].every((c) => !runColours(1).has(c)) && runColours(0).size > 0,
    'overlaid runs draw their path and robot in their own colours: ' + JSON.stringify(robots));
  check(problems.length === 0, 'overlay: no console errors: ' + problems.join('; '));
  await page.close();
}

// ---- a design study (open loop)
{
  const {page, problems} = await openReport(path.join(design, 'report.html'));
  await checkFigures(page, openFigures, 'design study');
  const torque = await figureLines(page, 'steering_torque');
  const servo = limitsOf(torque, 'steer_torque');
  check(servo.length === 1 && servo[0].yaxis === 'y2' && JSON.stringify(levels(servo[0])) === '[-60,60]',
    'design study: the servo\'s ±60 N m on the steering torque: ' + JSON.stringify(servo.map(levels)));
  check(limitsOf(torque, 'steer_stops').length === 1 && limitsOf(torque, 'steer_stops')[0].yaxis === 'y',
    'design study: the steering stops on the steering angle');
  check(limitsOf(await figureLines(page, 'drive_torque'), 'motor').length === 4,
    'design study: the motor limit of each wheel on the drive torque');
  check(limitsOf(await figureLines(page, 'accelerations'), 'lateral').length === 0,
    'design study: no lateral limit (an open-loop run has no trajectory)');
  check(problems.length === 0, 'design study: no console errors: ' + problems.join('; '));
  await page.close();
}

// ---- 60 s at 1 kHz
{
  const {page, problems, loadMs, renderMs, readyMs, firstMs} =
    await openReport(path.join(large, 'report.html'));
  const size = fs.statSync(path.join(large, 'report.html')).size;
  console.log('60 s at 1 kHz (' + (size / 1e6).toFixed(1) + ' MB): first view ' +
    Math.round(firstMs) + ' ms, every figure drawn ' +
    Math.round(readyMs) + ' ms after the navigation started (drawing ' + Math.round(renderMs) +
    ' ms; ' + loadMs + ' ms as seen by the test)');
  const info = await checkFigures(page, openFigures, '60 s at 1 kHz');
  const thinned = await page.evaluate(() => window.omnisteerReport.data.runs[0].series);
  const maxPoints = await page.evaluate(() => window.omnisteerReport.data.max_points);
  check(thinned.thinned && info.points[0] <= maxPoints && info.points[0] > maxPoints - 4,
    '60 s at 1 kHz is thinned to ' + info.points[0] + ' points (max ' + maxPoints + ')');
  check(problems.length === 0, '60 s at 1 kHz: no console errors: ' + problems.join('; '));
  await page.close();
}
// ---- the sweep report
{
  const {page, problems, loadMs} = await openReport(path.join(sweepDir, 'sweep_report.html'));
  console.log('sweep report: drawn ' + loadMs + ' ms as seen by the test');
  const csv = readResults(path.join(sweepDir, 'results.csv'));
  const col = (n) => csv.header.indexOf(n);
  const isNumber = (v) => v !== '' && Number.isFinite(Number(v));
  check(await page.locator('#results-table tbody tr').count() === csv.rows.length,
    'the table has one row per row of results.csv (' + csv.rows.length + ')');
  check(await page.locator('#results-table thead th').count() === csv.header.length + 1,
    'the table has every column of results.csv and the rerun command');
  // every row: its anchor and the command that reruns it, the sweep file from sweep.json
  const manifest = JSON.parse(fs.readFileSync(path.join(sweepDir, 'sweep.json'), 'utf8'));
  check(manifest.sweep_file === 'tests/integration/sweeps/small.yaml',
    'sweep.json names the sweep file: ' + manifest.sweep_file);
  const commands = await page.evaluate(() => [...document.querySelectorAll('#results-table tbody tr')]
    .map((tr) => ({id: tr.id, run: tr.getAttribute('data-run'),
      href: (tr.querySelector('a.run-link') || {}).getAttribute?.('href'),
      command: (tr.querySelector('td.rerun code') || {}).textContent})));
  check(commands.length === csv.rows.length && commands.every((c) => c.id === 'run-' + c.run &&
    c.href === '#run-' + c.run && c.command === 'omnisteer sweep tests/integration/sweeps/small.yaml' +
    ' --export ' + c.run + ' > run_' + c.run + '.yaml && omnisteer run run_' + c.run + '.yaml'),
  'every row has its anchor and its rerun command: ' + JSON.stringify(commands[0]));
  {
    // the command's export works from where the sweep ran and prints that run
    const c = commands[4];
    const m = /^omnisteer (sweep \S+ --export \d+) > /.exec(c.command);
    const r = m ? spawnSync(cli, m[1].split(' '), {cwd: root, encoding: 'utf8'}) : {status: -1};
    check(r.status === 0 && new RegExp('^# run ' + c.run + ' of the sweep').test(r.stdout),
      'the rerun command exports run ' + c.run + ': ' + (r.stderr || '').slice(0, 200));
  }
  const failedRows = csv.rows.filter((r) => r[col('status')] !== 'passed').length;
  check(failedRows === 3 && await page.locator('#results-table tr.failed').count() === failedRows,
    'the failed runs are marked (' + failedRows + ')');
  await page.check('#failed-only');
  check(await page.locator('#results-table tbody tr').count() === failedRows,
    'the filter shows only the runs that did not pass');
  await page.uncheck('#failed-only');
  const reasonShown = await page.locator('#results-table tr.failed td.reason').first().textContent();
  check(/vehicle\.mass/.test(reasonShown), 'a failed run shows its reason: ' + reasonShown);
  check(/3/.test(await page.textContent('#facts-table tr[data-key="failed"]')),
    'the header gives the failed runs');

  // the scatter plot: the runs with numbers on both axes, x from the drop-down
  const scatterCheck = async (xName, yName, label) => {
    const traces = await page.evaluate(() => window.omnisteerReport.scatter());
    const want = csv.rows.filter((r) => isNumber(r[col(xName)]) && isNumber(r[col(yName)]));
    const total = traces.reduce((n, t) => n + t.x.length, 0);
    check(total === want.length && traces.every((t) => t.x.length === t.y.length),
      label + ': the scatter draws ' + total + ' points, runs with numbers: ' + want.length);
    const byRun = new Map(want.map((r) => [Number(r[col('run_id')]), r]));
    let same = true;
    for (const t of traces) {
      t.runs.forEach((id, i) => {
        const r = byRun.get(id);
        same = same && r !== undefined && Math.abs(Number(r[col(xName)]) - t.x[i]) < 1e-9 &&
          Math.abs(Number(r[col(yName)]) - t.y[i]) < 1e-9;
      });
    }
    check(same, label + ': every point is its run\'s (' + xName + ', ' + yName + ')');
    return traces;
  };
  const axes = await page.evaluate(() => window.omnisteerReport.axes());
  const columns = await page.evaluate(() => window.omnisteerReport.data.columns.map((c) => c.name));
  check(columns[axes.x] === 'trajectory.speed_kmh' && columns[axes.y] === 'max_abs_cross_track_error_m',
    'default axes: ' + columns[axes.x] + ' / ' + columns[axes.y]);
  const before = await scatterCheck('trajectory.speed_kmh', 'max_abs_cross_track_error_m', 'default axes');
  const xTitle = () => page.evaluate(() => document.getElementById('fig-scatter').layout.xaxis.title.text);
  check(await xTitle() === 'trajectory.speed_kmh [km/h]', 'the x axis carries its unit: ' + await xTitle());
  await page.selectOption('#x-select', String(columns.indexOf('vehicle.mass')));
  await page.waitForTimeout(100);
  const after = await scatterCheck('vehicle.mass', 'max_abs_cross_track_error_m', 'x = vehicle.mass');
  check(JSON.stringify(before.map((t) => t.x)) !== JSON.stringify(after.map((t) => t.x)),
    'changing the x drop-down changes the plotted data');
  check(await xTitle() === 'vehicle.mass [kg]', 'the new x axis is named: ' + await xTitle());
  const height = await page.evaluate(() =>
    document.getElementById('fig-scatter').getBoundingClientRect().height);
  check(height > 400, 'the redrawn scatter keeps its height (' + height + ' px)');
  // the third varied key is the default colour; a click on a point goes to its row
  {
    check(axes.colour === columns.indexOf('vehicle.mass'),
      'the scatter is coloured by the other varied key by default: ' + axes.colour);
    const colours = await page.evaluate(() => document.getElementById('fig-scatter').data
      .map((t) => t.marker.color));
    check(colours.some((c) => Array.isArray(c) && new Set(c).size > 1),
      'the points carry the colour of their mass: ' + JSON.stringify(colours));
    const target = await page.evaluate(() => {
      const div = document.getElementById('fig-scatter');
      div.scrollIntoView({block: 'center'});
      const points = div.querySelectorAll('.scatterlayer .trace')[0].querySelectorAll('.point');
      const box = points[points.length - 1].getBoundingClientRect();
      return {x: box.left + box.width / 2, y: box.top + box.height / 2,
        run: div.data[0].customdata[points.length - 1]};
    });
    // plotly clicks the point it hovers: the pointer first rests on it
    await page.mouse.move(target.x, target.y);
    await page.waitForTimeout(200);
    await page.mouse.click(target.x, target.y);
    await page.waitForTimeout(200);
    const after = await page.evaluate((id) => {
      const tr = document.getElementById('run-' + id);
      const r = tr ? tr.getBoundingClientRect() : null;
      return {hash: window.location.hash, linked: tr ? tr.classList.contains('linked') : false,
        visible: r ? r.top >= 0 && r.bottom <= window.innerHeight + 1 : false};
    }, target.run);
    check(after.hash === '#run-' + target.run && after.linked && after.visible,
      'a click on the point of run ' + target.run + ' shows its row: ' + JSON.stringify(after));
  }
  await page.selectOption('#colour-select', String(columns.indexOf('trajectory.speed_kmh')));
  await page.waitForTimeout(100);
  await scatterCheck('vehicle.mass', 'max_abs_cross_track_error_m', 'coloured by speed');

  // sorting by a column, both ways
  const order = () => page.evaluate(() => [...document.querySelectorAll('#results-table tbody tr')]
    .map((tr) => tr.rowData[window.omnisteerReport.data.columns.findIndex((c) =>
      c.name === 'vehicle.mass')]));
  await page.click('#results-table th[data-col="' + columns.indexOf('vehicle.mass') + '"]');
  const up = await order();
  check(up.every((v, i) => i === 0 || v >= up[i - 1]), 'a click sorts ascending: ' + up);
  await page.click('#results-table th[data-col="' + columns.indexOf('vehicle.mass') + '"]');
  const down = await order();
  check(down.every((v, i) => i === 0 || v <= down[i - 1]), 'a second click sorts descending: ' + down);
  check(problems.length === 0, 'sweep report: no console errors or requests: ' + problems.join('; '));
  await page.close();
}
// ---- a sweep report opened at a row's address: the row shown and marked, even behind the filter
{
  const {page, problems} = await openReport(path.join(sweepDir, 'sweep_report.html'), '#run-7');
  const got = await page.evaluate(() => {
    const tr = document.getElementById('run-7');
    const r = tr ? tr.getBoundingClientRect() : null;
    return {linked: tr ? tr.classList.contains('linked') : false,
      visible: r ? r.top >= 0 && r.bottom <= window.innerHeight + 1 : false};
  });
  check(got.linked && got.visible, 'sweep_report.html#run-7 shows the row of run 7: ' +
    JSON.stringify(got));
  check(problems.length === 0, 'sweep report at #run-7: no console errors: ' + problems.join('; '));
  await page.close();
}
await browser.close();

// ------------------------------------------------------------------ PNG files
const pngFiles = closedFigures.concat(['path_detail']).map((id) => path.join(pngDir, id + '.png'))
  .concat([path.join(sweepPng, 'scatter.png'), path.join(fastestPng, 'speed_profile.png')]);
check(!fs.existsSync(path.join(pngDir, 'speed_profile.png')),
  'no speed_profile.png for a run on the given speeds');
for (const file of pngFiles) {
  const id = path.basename(file, '.png');
  if (!fs.existsSync(file)) { check(false, 'PNG ' + file + ' exists'); continue; }
  const b = fs.readFileSync(file);
  const signature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  check(b.subarray(0, 8).equals(signature), id + '.png has the PNG signature');
  check(b.subarray(12, 16).toString('latin1') === 'IHDR', id + '.png starts with IHDR');
  const width = b.readUInt32BE(16), height = b.readUInt32BE(20);
  check(width === 1400 && height === 800, id + '.png is 1400×800, is ' + width + '×' + height);
  check(b.length > 20000, id + '.png is more than 20 kB (' + b.length + ' bytes): not blank');
}

if (failures > 0) {
  console.error(failures + ' check(s) failed');
  process.exit(1);
}
console.log('report browser test: all checks passed');
