// omnisteer run report: draws the runs embedded in #omnisteer-data (see
// omnisteer/report/report_page.h for the data layout and docs/report.md for the figures).
//
// window.omnisteerReport = {data, figures, setTime(t), time()} is what the browser test reads:
// `figures` lists every figure drawn with, per trace, the run and channel it shows and its length.
(function () {
  'use strict';

  const DEG = 180 / Math.PI;
  const data = JSON.parse(document.getElementById('omnisteer-data').textContent);
  const runs = data.runs;
  const multi = runs.length > 1;
  // `#png=<figure>&w=<px>&h=<px>`: draw that figure alone at that size (for a screenshot);
  // `#pngs=<figure>,<figure>,…&w=<px>&h=<px>`: draw them one after the other at that size and
  // put each as a PNG data URL into <pre class="png-out" data-figure="…"> (the PNG export, which
  // reads them from Chromium's --dump-dom)
  const hashValue = (key) => (new RegExp('[#&]' + key + '=([A-Za-z0-9_.,-]+)')
    .exec(window.location.hash) || [])[1] || null;
  const pngBatch = hashValue('pngs') ? hashValue('pngs').split(',').filter((f) => f) : null;
  // the figure drawn in PNG mode (a batch sets it to each of its figures in turn); the figure
  // builders read it for the size, the title and what to leave out
  let pngFigure = pngBatch ? pngBatch[0] : hashValue('png');
  const pngWidth = Number(hashValue('w')) || window.innerWidth;
  const pngHeight = Number(hashValue('h')) || window.innerHeight;

  // ---------------------------------------------------------------- channels of a run
  for (const run of runs) {
    run.channelMap = new Map();
    for (const c of run.series.channels) run.channelMap.set(c.name, c);
    const wheels = run.description && run.description.vehicle ? run.description.vehicle.wheels : null;
    run.wheelNames = wheels ? wheels.map((w) => w.name)
      : run.series.channels.map((c) => c.name).filter((n) => /^delta_/.test(n) &&
          !/^delta_(target|rate)_/.test(n)).map((n) => n.slice(6));
    run.geometry = vehicleGeometry(run);
  }

  // the rectangle and wheels of a run: run.json, else the thesis robot (Tab. B.4, .tir R0/WIDTH)
  function vehicleGeometry(run) {
    const v = run.description && run.description.vehicle;
    if (v) {
      return {
        wheels: v.wheels.map((w) => ({name: w.name, x: w.x_m, y: w.y_m})),
        radius: v.tyre_radius_m,
        width: v.tyre_width_m,
        front: v.footprint.front_m, rear: v.footprint.rear_m,
        left: v.footprint.left_m, right: v.footprint.right_m,
      };
    }
    const wheels = [{name: 'fl', x: 0.5021, y: 0.5}, {name: 'fr', x: 0.5021, y: -0.5},
      {name: 'rl', x: -0.4979, y: 0.5}, {name: 'rr', x: -0.4979, y: -0.5}];
    return {wheels, radius: 0.215, width: 0.105, front: 0.7171, rear: -0.7129, left: 0.5525,
      right: -0.5525};
  }

  // ---------------------------------------------------------------- figure definitions
  // A figure is a column of panels sharing the time axis; a panel lists traces by channel name,
  // `{w}` stands for each wheel. scale converts the file's SI unit to the unit on the axis.
  // One colour per wheel (fl, fr, rl, rr, …), the same in every figure; one dash per quantity
  // (measured solid, target dashed, estimate or reference dotted). Overlaid runs: each run its
  // own hue family, its wheels shades of it, its path and robot in its hue.
  const wheelColours = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#8c564b', '#e377c2'];
  const runHues = [212, 4, 130, 282, 32, 180];  // blue, red, green, purple, orange, teal
  const runHue = (r) => runHues[r % runHues.length];
  function wheelColour(r, wi) {
    if (!multi) return wheelColours[wi % wheelColours.length];
    const light = [24, 38, 52, 66, 31, 45][wi % 6];
    return 'hsl(' + runHue(r) + ', 72%, ' + light + '%)';
  }
  // a run's lines that are not per wheel (speed, body angle, accelerations, …)
  function runColour(r) {
    return multi ? 'hsl(' + runHue(r) + ', 78%, 36%)' : '#1f3f73';
  }
  // the driven path: red for one run (the thesis's convention), else the run's hue
  function pathColour(r) {
    return multi ? 'hsl(' + runHue(r) + ', 80%, 42%)' : '#d62728';
  }
  function runFill(r) {
    return multi ? 'hsla(' + runHue(r) + ', 70%, 50%, 0.25)' : 'rgba(31,119,180,0.25)';
  }
  const closedLoopFigures = [
    {id: 'deviation', title: 'Deviation from the path and look-ahead distance',
      thesis: 'Fig. 4.43, 4.47–4.49, 4.51, 4.59, 4.66, 4.68, 4.74, 4.81, 4.86, 4.88',
      panels: [
        {unit: 'cross-track error S_e [m]', traces: [
          {ch: 'cross_track', name: 'S_e (true position)'},
          {ch: 'cross_track_ctrl', name: 'S_e (controller)', dash: 'dot'}]},
        {unit: 'look-ahead [m]', traces: [{ch: 'look_ahead', name: 'look-ahead distance'}]}]},
    {id: 'speed', title: 'Target and actual speed',
      thesis: 'Fig. 4.31, 4.44, 4.52, 4.67, 4.69, 4.79, 4.87, 4.95',
      panels: [{unit: 'speed [m/s]', traces: [
        {ch: 'v_ref', name: 'v of the reference', dash: 'dot', colour: '#000000'},
        {ch: 'v_target', name: 'v target (controller)', dash: 'dash'},
        {ch: 'speed', name: 'v actual'}]}]},
    {id: 'body_angle', title: 'Body angle and body rate with their targets',
      thesis: 'Fig. 4.45, 4.46, 4.55, 4.60, 4.76, 4.77',
      panels: [
        {unit: 'body angle φ [deg]', scale: DEG, traces: [
          {ch: 'phi_target', name: 'φ target', dash: 'dash'},
          {ch: 'phi', name: 'φ actual'}]},
        {unit: 'body rate [deg/s]', scale: DEG, traces: [
          {ch: 'omega_b', name: 'ω target', dash: 'dash'},
          {ch: 'yaw_rate', name: 'ψ̇ actual'}]}]},
    {id: 'steering', title: 'Steering angle per wheel: target and actual',
      thesis: 'Fig. 4.30, 4.61, 4.83', perWheel: true,
      panels: [{unit: 'δ_{w} [deg]', scale: DEG, traces: [
        {ch: 'delta_target_{w}', name: 'δ target {w}', dash: 'dash'},
        {ch: 'delta_{w}', name: 'δ actual {w}'}], limits: ['steer_stops']}]},
    {id: 'wheel_speed', title: 'Wheel speed per wheel: target and actual',
      thesis: 'Fig. 4.35, 4.38, 4.62, 4.75', perWheel: true,
      panels: [{unit: 'ω_{w} [rad/s]', traces: [
        {ch: 'omega_target_{w}', name: 'ω target {w}', dash: 'dash'},
        {ch: 'omega_{w}', name: 'ω actual {w}'}]}]},
    {id: 'torques', title: 'Steering and drive torques with the observed restoring torques',
      thesis: 'Fig. 4.32–4.34, 4.36, 4.37, 4.39, 4.91, 4.92',
      panels: [
        {unit: 'steering torque [N m]', traces: [
          {ch: 'steer_torque_{w}', name: 'steering torque {w}'},
          {ch: 'steer_restoring_{w}', name: 'steering restoring (observer) {w}', dash: 'dot'}],
        limits: ['steer_torque']},
        {unit: 'drive torque at the wheel [N m]', traces: [
          {ch: 'drive_torque_{w}', name: 'drive torque {w}'},
          {ch: 'drive_restoring_{w}', name: 'drive restoring (observer) {w}', dash: 'dot'}],
        limits: ['motor']}]},
    {id: 'wheel_loads', title: 'Wheel loads (zero: the wheel lifts off)',
      thesis: 'Fig. 4.41, 4.93, 4.94', liftOff: true,
      panels: [{unit: 'wheel load F_z [N]', traces: [{ch: 'fz_{w}', name: 'F_z {w}'}]}]},
    {id: 'slip', title: 'Slip ratios and slip angles',
      thesis: 'Fig. 4.64',
      panels: [
        {unit: 'slip ratio κ [-]', traces: [{ch: 'kappa_{w}', name: 'κ {w}'}]},
        {unit: 'slip angle α [deg]', scale: DEG, traces: [{ch: 'alpha_{w}', name: 'α {w}'}]}]},
    {id: 'accelerations', title: 'Accelerations of the body',
      thesis: 'Fig. 4.40, 4.50, 4.53, 4.63, 4.65, 4.78, 4.89, 4.90',
      panels: [
        {unit: 'longitudinal a_x [m/s²]', traces: [{ch: 'ax', name: 'a_x'}]},
        {unit: 'lateral a_y [m/s²]', traces: [{ch: 'ay', name: 'a_y'}], limits: ['lateral']}]},
  ];
  const openLoopFigures = [
    {id: 'speed', title: 'Speed', thesis: 'Fig. 3.8, 3.16, 3.24',
      panels: [{unit: 'speed [m/s]', traces: [{ch: 'speed', name: 'v'}]}]},
    {id: 'wheel_loads', title: 'Wheel loads (zero: the wheel lifts off)',
      thesis: 'Fig. 3.13, 3.14, 3.18', liftOff: true,
      panels: [{unit: 'wheel load F_z [N]', traces: [{ch: 'fz_{w}', name: 'F_z {w}'}]}]},
    {id: 'slip', title: 'Slip ratios and slip angles', thesis: 'Fig. 3.11, 3.12',
      panels: [
        {unit: 'slip ratio κ [-]', traces: [{ch: 'kappa_{w}', name: 'κ {w}'}]},
        {unit: 'slip angle α [deg]', scale: DEG, traces: [{ch: 'alpha_{w}', name: 'α {w}'}]}]},
    {id: 'accelerations', title: 'Longitudinal and lateral acceleration',
      thesis: 'Fig. 3.10, 3.15',
      panels: [
        {unit: 'longitudinal a_x [m/s²]', traces: [{ch: 'ax', name: 'a_x'}]},
        {unit: 'lateral a_y [m/s²]', traces: [{ch: 'ay', name: 'a_y'}], limits: ['lateral']}]},
    {id: 'steering_torque', title: 'Steering angle and steering torque',
      thesis: 'Fig. 3.17, 3.21, 3.23',
      panels: [
        {unit: 'steering angle δ [deg]', scale: DEG, traces: [
          {ch: 'delta_target_{w}', name: 'δ target {w}', dash: 'dash'},
          {ch: 'delta_{w}', name: 'δ {w}'}], limits: ['steer_stops']},
        {unit: 'steering torque [N m]', traces: [
          {ch: 'steer_torque_{w}', name: 'applied {w}'},
          {ch: 'steer_demand_{w}', name: 'demand {w}', dash: 'dot'}], limits: ['steer_torque']},
        {unit: 'tyre moment about the steering axis [N m]', traces: [
          {ch: 'mz_{w}', name: 'M_z {w}'},
          {ch: 'bore_{w}', name: 'bore torque {w}', dash: 'dot'}]}]},
    {id: 'drive_torque', title: 'Drive torque and wheel speed', thesis: 'Fig. 3.9',
      panels: [
        {unit: 'drive torque at the wheel [N m]', traces: [
          {ch: 'drive_torque_{w}', name: 'drive torque {w}'},
          {ch: 'brake_torque_{w}', name: 'brake torque {w}', dash: 'dot'}], limits: ['motor']},
        {unit: 'wheel speed ω [rad/s]', traces: [
          {ch: 'omega_target_{w}', name: 'ω target {w}', dash: 'dash'},
          {ch: 'omega_{w}', name: 'ω {w}'}]}]},
  ];

  // ---------------------------------------------------------------- helpers
  const runDashes = ['solid', 'longdash', 'dashdot', 'dot'];

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function fmt(v, digits) {
    if (v === null || v === undefined) return '–';
    if (typeof v !== 'number') return String(v);
    if (Number.isInteger(v)) return String(v);
    return v.toPrecision(digits || 4).replace(/\.?0+(e|$)/, '$1');
  }
  function scaled(values, scale) {
    if (!scale || scale === 1) return values;
    const out = new Array(values.length);
    for (let i = 0; i < values.length; ++i) out[i] = values[i] === null ? null : values[i] * scale;
    return out;
  }
  function lowerBound(a, v) {  // last index i with a[i] <= v (0 when v < a[0])
    let lo = 0, hi = a.length - 1;
    if (v <= a[0]) return 0;
    if (v >= a[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= v) lo = mid; else hi = mid;
    }
    return lo;
  }

  // ---------------------------------------------------------------- header, verdict, events
  // the thresholds of the verdict, from the run (run.json's limits and vehicle) where they are
  // the run's, else the page's own rule; null: the metric has none
  const runLimits = (run) => (run.description && run.description.limits) || {};
  function motorPeaks(run) {  // the largest torque at the wheel: driving, braking [N m]
    const m = run.description && run.description.vehicle && run.description.vehicle.motor;
    return m ? [m.peak_torque_nm * m.gear_ratio * m.gear_efficiency,
      m.peak_torque_nm * m.gear_ratio / m.gear_efficiency] : null;
  }
  function steerLimit(run) {
    const l = runLimits(run).steering_torque_nm;
    return l ? Math.max(Math.abs(l.min), Math.abs(l.max)) : null;
  }
  const thresholds = {
    termination: () => 'goal reached, completed or duration',
    cones_hit: () => '= 0',
    final_position_error_m: (run) => (typeof runLimits(run).goal_tolerance_m === 'number'
      ? '≤ ' + fmt(runLimits(run).goal_tolerance_m) + ' (goal tolerance)' : null),
    max_lateral_acceleration_g: (run) => (typeof runLimits(run).lateral_acceleration_g === 'number'
      ? '≤ ' + fmt(runLimits(run).lateral_acceleration_g) + ' (trajectory limit)' : null),
    max_abs_steering_torque_nm: (run) => (steerLimit(run) !== null
      ? '≤ ' + fmt(steerLimit(run)) + ' (saturation)' : null),
    max_abs_drive_torque_nm: (run) => (motorPeaks(run) ? '≤ ' + fmt(motorPeaks(run)[0]) +
      ' driving, ' + fmt(motorPeaks(run)[1]) + ' braking (motor peak at the wheel)' : null),
    min_wheel_load_n: () => '> 0 (lift-off)',
    circulating_energy_share: () => '≤ 3',
    wheel_lift_time_s: () => '= 0',
  };
  function verdictRows() {
    const rows = [
      ['termination', 'how the run ended', (s) => s.termination + (s.termination_detail ?
        ' (' + s.termination_detail + ')' : ''),
      (s) => ['goal_reached', 'completed', 'duration'].includes(s.termination) ? 'good' : 'bad'],
      ['time_to_goal_s', 'time to the goal [s]'],
      ['cones_hit', 'cones hit (ISO 3888-2)', null, (s) => (s.cones_hit === 0 ? 'good' : 'bad')],
      ['max_abs_cross_track_error_m', 'max |cross-track error| [m]'],
      ['rms_cross_track_error_m', 'rms cross-track error [m]'],
      ['final_position_error_m', 'final position error [m]', null,
        (s, run) => (typeof runLimits(run).goal_tolerance_m === 'number' &&
          s.final_position_error_m > runLimits(run).goal_tolerance_m ? 'warn' : '')],
      ['max_abs_body_angle_error_rad', 'max |body angle error| [deg]', (s) => fmt(
        s.max_abs_body_angle_error_rad * DEG)],
      ['max_lateral_acceleration_g', 'max lateral acceleration [g]', null,
        (s, run) => (typeof runLimits(run).lateral_acceleration_g === 'number' &&
          s.max_lateral_acceleration_g > runLimits(run).lateral_acceleration_g ? 'warn' : '')],
      ['max_longitudinal_acceleration_g', 'max longitudinal acceleration [g]'],
      ['min_longitudinal_acceleration_g', 'min longitudinal acceleration [g]'],
      ['max_abs_steering_torque_nm', 'max |steering torque| [N m]', null,
        (s, run) => (steerLimit(run) !== null &&
          s.max_abs_steering_torque_nm >= 0.999 * steerLimit(run) ? 'warn' : '')],
      ['max_abs_drive_torque_nm', 'max |drive torque| [N m]', null,
        (s, run) => (motorPeaks(run) && s.max_abs_drive_torque_nm >= 0.999 * motorPeaks(run)[0]
          ? 'warn' : '')],
      ['min_wheel_load_n', 'min wheel load [N]', (s) => fmt(s.min_wheel_load_n) +
        (s.min_wheel_load_wheel ? ' (' + s.min_wheel_load_wheel + ')' : ''),
      (s) => (s.min_wheel_load_n > 0 ? 'good' : 'bad')],
      ['drive_energy_wh', 'motor energy in [Wh]'],
      ['regenerated_energy_wh', 'motor energy back (regenerated) [Wh]'],
      ['circulating_energy_share', 'energy circulating between the wheels [% of the energy in]',
        (s) => (s.circulating_energy_share === null ? '–' :
          fmt(100 * s.circulating_energy_share)),
        (s) => (s.circulating_energy_share === null || s.circulating_energy_share <= 0.03 ?
          'good' : 'warn')],
      ['wheel_lift_time_s', 'wheel lift time [s]', null,
        (s) => (s.wheel_lift_time_s > 0 ? 'warn' : 'good')],
      ['plant_warnings', 'plant warnings [wheel-steps]: tyre input at the .tir range end, ' +
        'non-finite torque applied as 0, wheel lifted', (s) => (s.plant_warnings ?
        [s.plant_warnings.tyre_input_clamped, s.plant_warnings.non_finite_input_zeroed,
          s.plant_warnings.wheel_lifted].join(' / ') : '–'),
      (s) => (!s.plant_warnings ? '' : s.plant_warnings.tyre_input_clamped > 0 ||
        s.plant_warnings.non_finite_input_zeroed > 0 ? 'warn' : 'good')],
      ['final_speed_mps', 'final speed [m/s]'],
      ['distance_m', 'distance driven [m]'],
      ['simulated_time_s', 'simulated time [s]'],
      ['real_time_factor', 'real-time factor'],
    ];
    return rows.filter((r) => runs.some((run) => r[0] in run.summary));
  }

  function buildHeader() {
    document.getElementById('report-title').textContent = 'omnisteer report: ' + data.title;
    const parts = runs.map((r) => r.name + ' (' + r.kind.replace('_', ' ') + ', ' +
      fmt(r.duration_s, 5) + ' s, ' + r.rows + ' rows' +
      (r.series.thinned ? ', plots show ' + r.series.points + ' points per trace (min/max)' : '') +
      (r.description && r.description.overrides && r.description.overrides.length ?
        ', with --set ' + r.description.overrides.join(' --set ') : '') +
      ', folder ' + r.folder + ')');
    document.getElementById('report-meta').textContent = parts.join(' · ');
    document.getElementById('report-footer').textContent =
      'Written by ' + data.generator + '. Angles are shown in degrees; the files hold SI units ' +
      'and radians. Thinned for display only: the run folders keep every row.';
  }

  function buildVerdict() {
    const table = el('table', {id: 'verdict-table'});
    const head = el('tr');
    head.appendChild(el('th', {}, 'metric'));
    for (const r of runs) head.appendChild(el('th', {}, r.name + ' (threshold)'));
    table.appendChild(head);
    for (const [key, label, show, judge] of verdictRows()) {
      const tr = el('tr', {'data-key': key});
      tr.appendChild(el('td', {}, label));
      for (const r of runs) {
        const s = r.summary;
        const present = key in s;
        const td = el('td', {class: typeof s[key] === 'number' ? 'num' : ''},
          present ? (show ? show(s) : fmt(s[key])) : '–');
        if (present && judge && s[key] !== null) {
          const verdict = judge(s, r);
          if (verdict) td.classList.add(verdict);
        }
        // the threshold beside the value
        const threshold = present && thresholds[key] ? thresholds[key](r) : null;
        if (threshold) {
          td.setAttribute('data-threshold', threshold);
          td.appendChild(el('span', {class: 'threshold'}, ' ' + threshold));
        }
        tr.appendChild(td);
      }
      table.appendChild(tr);
    }
    const box = document.getElementById('verdict');
    box.appendChild(table);
    // every field of summary.json
    const details = el('details');
    details.appendChild(el('summary', {}, 'every field of summary.json'));
    const all = el('table');
    const keys = [...new Set(runs.flatMap((r) => Object.keys(r.summary)))]
      .filter((k) => k !== 'monitor_events');
    for (const k of keys) {
      const tr = el('tr');
      tr.appendChild(el('td', {}, k));
      for (const r of runs) {
        const v = r.summary[k];
        tr.appendChild(el('td', {class: typeof v === 'number' ? 'num' : ''},
          typeof v === 'object' && v !== null ? JSON.stringify(v) : fmt(v, 6)));
      }
      all.appendChild(tr);
    }
    details.appendChild(all);
    box.appendChild(details);

    const events = document.getElementById('events');
    const list = runs.flatMap((r) => (r.summary.monitor_events || []).map((e) => [r, e]));
    if (list.length === 0) {
      events.appendChild(el('p', {id: 'no-events'}, runs.some((r) => 'monitor_events' in r.summary)
        ? 'No monitor event: no fault, no warning.' : 'Open-loop run: no monitors.'));
    } else {
      const t = el('table', {id: 'events-table'});
      const h = el('tr');
      for (const c of (multi ? ['run'] : []).concat(['t [s]', 'monitor', 'wheel', 'value',
        'severity'])) h.appendChild(el('th', {}, c));
      t.appendChild(h);
      for (const [r, e] of list) {
        const tr = el('tr');
        if (multi) tr.appendChild(el('td', {}, r.name));
        tr.appendChild(el('td', {class: 'num'}, fmt(e.time_s, 5)));
        tr.appendChild(el('td', {}, e.monitor));
        tr.appendChild(el('td', {}, e.wheel === null ? '–' : e.wheel));
        tr.appendChild(el('td', {class: 'num'}, fmt(e.value)));
        tr.appendChild(el('td', {class: e.severity === 'fault' ? 'bad' : 'warn'}, e.severity));
        t.appendChild(tr);
      }
      events.appendChild(t);
    }
    // the injected faults: when each began, which monitor caught it and how late
    const faults = runs.flatMap((r) => (r.summary.injected_faults || []).map((f) => [r, f]));
    if (faults.length > 0) {
      const t = el('table', {id: 'faults-table'});
      const h = el('tr');
      for (const c of (multi ? ['run'] : []).concat(['injected fault', 'wheel', 'at [s]',
        'detected at [s]', 'monitor', 'latency [s]'])) h.appendChild(el('th', {}, c));
      t.appendChild(h);
      for (const [r, f] of faults) {
        const tr = el('tr');
        if (multi) tr.appendChild(el('td', {}, r.name));
        tr.appendChild(el('td', {}, f.type));
        tr.appendChild(el('td', {}, f.wheel === null ? '–' : f.wheel));
        tr.appendChild(el('td', {class: 'num'}, fmt(f.at_s, 5)));
        const seen = f.detected_at_s !== null;
        tr.appendChild(el('td', {class: 'num ' + (seen || !f.applied ? '' : 'bad')},
          seen ? fmt(f.detected_at_s, 5) : (f.applied ? 'not detected' : 'not reached')));
        tr.appendChild(el('td', {}, seen ? f.monitor : '–'));
        tr.appendChild(el('td', {class: 'num'}, seen ? fmt(f.latency_s, 3) : '–'));
        t.appendChild(tr);
      }
      events.appendChild(t);
    }
    const notes = runs.flatMap((r) => r.notes.map((n) => r.name + ': ' + n));
    if (notes.length > 0) {
      const ul = el('ul', {class: 'notes'});
      for (const n of notes) ul.appendChild(el('li', {}, n));
      document.getElementById('notes').appendChild(ul);
    }
  }

  // ---------------------------------------------------------------- time figures
  const figures = [];          // what window.omnisteerReport.figures lists
  const timeDivs = [];         // divs of the time figures (linked axes, cursor)
  let currentTime = 0;

  function expandTraces(fig, run, wheel) {
    const out = [];
    fig.panels.forEach((panel, p) => {
      panel.traces.forEach((spec, si) => {
        const wheels = spec.ch.includes('{w}') ? (wheel ? [wheel] : run.wheelNames) : [null];
        wheels.forEach((w, wi) => {
          const ch = w ? spec.ch.replace('{w}', w) : spec.ch;
          const channel = run.channelMap.get(ch);
          if (!channel) return;
          out.push({panel: p, spec, wheel: w, wheelIndex: w ? run.wheelNames.indexOf(w) : si + wi,
            channel, unit: w ? panel.unit.replace('{w}', w) : panel.unit, scale: panel.scale});
        });
      });
    });
    return out;
  }

  function figurePanels(fig) {
    // a per-wheel figure has one panel per wheel of the first run
    if (!fig.perWheel) return fig.panels.map((p, i) => ({index: i, unit: p.unit, wheel: null}));
    return runs[0].wheelNames.map((w, i) => ({index: i, unit: fig.panels[0].unit.replace('{w}', w),
      wheel: w}));
  }

  // the limits a panel draws (`limits` of its definition), from the run's run.json: each a
  // trace named after the limit (meta.limit) beside the data, not hovered
  const dashWords = {solid: 'solid', dash: 'dashed', dot: 'dotted', dashdot: 'dash-dot',
    longdash: 'long dashes'};
  function limitLine(t, values) {  // horizontal lines over the run's time span
    const x = [], y = [];
    values.forEach((v, i) => {
      if (i > 0) { x.push(null); y.push(null); }
      x.push(t[0], t[t.length - 1]);
      y.push(v, v);
    });
    return {x, y};
  }
  // the largest torque at the wheel the motor gives at wheel rate w [rad/s], driving (the torque
  // along the rotation: ·gear·η) and regenerating (against it: ·gear/η), plant::MotorTorqueLimit
  function motorLimit(m, w, regenerating) {
    const a = Math.abs(w);
    const motor = a <= m.base_wheel_speed_rads ? m.peak_torque_nm
      : a <= m.max_wheel_speed_rads ? m.peak_torque_nm * m.base_wheel_speed_rads / a : 0;
    if (regenerating && !m.regenerative) return 0;
    return motor * m.gear_ratio * (regenerating ? 1 / m.gear_efficiency : m.gear_efficiency);
  }
  // a pair of limits as text: ±a when symmetric
  const pairText = (lo, hi, unit) => (Math.abs(lo + hi) <= 1e-9 * Math.abs(hi)
    ? '±' + fmt(hi, 4) + unit : fmt(lo, 4) + unit + ' / ' + fmt(hi, 4) + unit);
  function limitTraces(kind, run, r, wheels, scale) {
    const d = run.description || {};
    const limits = d.limits || {};
    const v = d.vehicle || {};
    const t = run.series.t;
    const tag = multi ? run.name + ' · ' : '';
    const colour = multi ? runColour(r) : '#000000';
    const line = (width, dash, c) => ({color: c || colour, width, dash});
    const out = [];
    if (kind === 'steer_torque' && limits.steering_torque_nm) {
      const {min, max} = limits.steering_torque_nm;
      out.push(Object.assign(limitLine(t, [max, min]), {name: tag + 'steering torque limit ' +
        pairText(min, max, ' N m'), line: line(1.3, 'longdash'),
      meta: {limit: 'steer_torque', run: r, values: [min, max]}}));
    }
    if (kind === 'lateral' && typeof limits.lateral_acceleration_g === 'number') {
      const g = limits.lateral_acceleration_g;
      const a = g * (v.gravity_mps2 || 9.81);
      out.push(Object.assign(limitLine(t, [a, -a]), {name: tag + 'lateral limit ±' + fmt(g) +
        ' g (' + fmt(a, 3) + ' m/s²)', line: line(1.3, 'longdash'),
      meta: {limit: 'lateral', run: r, values: [-a, a]}}));
    }
    if (kind === 'steer_stops' && v.wheels) {
      // one line pair per distinct pair of stops of the wheels drawn
      const pairs = new Map();
      for (const w of v.wheels) {
        if (!wheels.includes(w.name)) continue;
        const key = w.min_steer_rad + ',' + w.max_steer_rad;
        if (!pairs.has(key)) pairs.set(key, [w.min_steer_rad * scale, w.max_steer_rad * scale]);
      }
      for (const [lo, hi] of pairs.values()) {
        out.push(Object.assign(limitLine(t, [hi, lo]), {name: tag + 'steering stops ' +
          pairText(lo, hi, '°'), line: line(1.3, 'longdash'),
        meta: {limit: 'steer_stops', run: r, values: [lo, hi]}}));
      }
    }
    if (kind === 'motor' && v.motor) {
      for (const w of wheels) {
        const omega = run.channelMap.get('omega_' + w);
        if (!omega) continue;
        const wi = run.wheelNames.indexOf(w);
        // positive torque regenerates when the wheel turns backwards, negative when forwards;
        // beyond the top speed the motor gives nothing, but the line holds the value at the top
        // speed (a wheel held at its top speed dithers across it: a drop to zero and back at
        // every sample would hide the limit the torque runs along)
        const top = v.motor.max_wheel_speed_rads;
        const held = (o) => Math.max(-top, Math.min(top, o));
        const up = omega.y.map((o) => (o === null ? null : motorLimit(v.motor, held(o), o < -1e-6)));
        const down = omega.y.map((o) => (o === null ? null
          : -motorLimit(v.motor, held(o), o > 1e-6)));
        out.push({x: t.concat([null], t), y: up.concat([null], down),
          name: tag + 'motor limit ' + w, showlegend: false, legendgroup: 'wheel-' + r + '-' + w,
          line: line(1, 'dashdot', wheelColour(r, wi)), opacity: 0.75,
          meta: {limit: 'motor', run: r, wheel: w}});
      }
    }
    return out.map((x) => Object.assign({type: 'scatter', mode: 'lines', hoverinfo: 'skip'}, x));
  }
  // a legend entry only (no data): what a colour or a dash stands for
  function keyTrace(name, colour, dash, group, meta) {
    return {type: 'scatter', mode: 'lines', name, x: [null], y: [null], hoverinfo: 'skip',
      line: {color: colour, width: 2, dash}, legendgroup: group, showlegend: true, meta};
  }

  function makeTimeFigure(fig, container) {
    const panels = figurePanels(fig);
    const traces = [];
    const listed = [];
    const wheelKeys = [];            // one legend entry per wheel (per run): its colour
    const seenWheels = new Set();
    const quantityKeys = new Map();  // one per quantity of the wheels: its dash
    const limitList = [];            // [panel, trace] of every limit drawn
    const dataRange = panels.map(() => ({lo: Infinity, hi: -Infinity}));
    runs.forEach((run, r) => {
      panels.forEach((panel, p) => {
        const specs = fig.perWheel ? expandTraces(fig, run, panel.wheel)
          : expandTraces(fig, run, null).filter((x) => x.panel === p);
        const tag = multi ? run.name + ' · ' : '';
        for (const x of specs) {
          const dash = x.spec.dash || 'solid';
          const y = scaled(x.channel.y, x.scale);
          for (const value of y) {
            if (value === null || !Number.isFinite(value)) continue;
            if (value < dataRange[p].lo) dataRange[p].lo = value;
            if (value > dataRange[p].hi) dataRange[p].hi = value;
          }
          let colour, group, showlegend;
          if (x.wheel) {
            // the wheel's colour; the quantity's dash, said once in the legend
            colour = wheelColour(r, x.wheelIndex);
            group = 'wheel-' + r + '-' + x.wheel;
            showlegend = false;
            if (!seenWheels.has(group)) {
              seenWheels.add(group);
              wheelKeys.push(keyTrace(tag + x.wheel, colour, 'solid', group,
                {legend: 'wheel', run: r, wheel: x.wheel}));
            }
            const quantity = x.spec.name.replace(/ ?\{w\}/, '');
            if (!quantityKeys.has(quantity)) quantityKeys.set(quantity, dash);
          } else {
            colour = runColour(r);
            group = multi ? run.name : undefined;
            showlegend = true;
          }
          traces.push({
            showlegend,
            type: 'scatter', mode: 'lines',
            name: tag + x.spec.name.replace('{w}', x.wheel || ''),
            x: run.series.t, y,
            xaxis: 'x', yaxis: p === 0 ? 'y' : 'y' + (p + 1),
            line: {width: 1.4, color: colour, dash},
            legendgroup: group,
            meta: {run: r, channel: x.channel.name, wheel: x.wheel || undefined},
            hovertemplate: '%{y:.4g}',
          });
          listed.push({run: r, channel: x.channel.name, length: run.series.t.length});
        }
        // the limits of this panel
        const def = fig.perWheel ? fig.panels[0] : fig.panels[p];
        const drawn = fig.perWheel ? [panel.wheel] : run.wheelNames;
        for (const kind of def.limits || []) {
          for (const lt of limitTraces(kind, run, r, drawn, def.scale || 1)) {
            lt.xaxis = 'x';
            lt.yaxis = p === 0 ? 'y' : 'y' + (p + 1);
            // one legend entry per limit and run (the per-wheel panels repeat it)
            if (lt.showlegend === undefined) {
              lt.showlegend = !limitList.some(([, o]) => o.name === lt.name);
              lt.legendgroup = 'limit-' + kind + '-' + r;
            }
            limitList.push([p, lt]);
          }
        }
      });
    });
    if (traces.length === 0) return null;
    // the legend: the wheels' colours, the quantities' dashes, the limits, then the rest
    const keys = wheelKeys.slice();
    if (quantityKeys.size > 1 || limitList.some(([, lt]) => lt.meta.limit === 'motor')) {
      for (const [quantity, dash] of quantityKeys) {
        keys.push(keyTrace(quantity + ', ' + dashWords[dash], '#555555', dash, 'quantity-' +
          quantity, {legend: 'quantity', dash}));
      }
    }
    if (limitList.some(([, lt]) => lt.meta.limit === 'motor')) {
      keys.push(keyTrace('motor torque–speed limit T(Ω)·gear·η, ·gear/η braking, dash-dot',
        '#555555', 'dashdot', 'quantity-motor-limit', {legend: 'quantity', dash: 'dashdot'}));
    }
    const dataTraces = traces.splice(0, traces.length);
    traces.push(...keys, ...dataTraces, ...limitList.map(([, lt]) => lt));

    const n = panels.length;
    const gap = 0.045;
    const h = (1 - gap * (n - 1)) / n;
    const layout = {
      margin: {l: 72, r: 20, t: pngFigure ? 48 : 10, b: 96},
      height: pngFigure ? pngHeight : Math.max(280, 190 * n + 90),
      width: pngFigure ? pngWidth : undefined,
      title: pngFigure ? {text: fig.title + ' — ' + data.title, x: 0.01, font: {size: 16}} : undefined,
      showlegend: true,
      // below the time axis and its title, whatever the figure's height
      legend: {orientation: 'h', x: 0, xanchor: 'left', yanchor: 'top', font: {size: 11},
        y: -60 / ((pngFigure ? pngHeight : Math.max(280, 190 * n + 90)) - (pngFigure ? 48 : 10) - 96)},
      hovermode: 'x unified',
      xaxis: {title: {text: 't [s]'}, anchor: 'y' + (n > 1 ? n : ''), showgrid: true,
        zeroline: false, showspikes: false},
      shapes: [],
      font: {family: 'system-ui, DejaVu Sans, sans-serif', size: 12},
      plot_bgcolor: '#ffffff', paper_bgcolor: '#ffffff',
    };
    panels.forEach((panel, p) => {
      const key = p === 0 ? 'yaxis' : 'yaxis' + (p + 1);
      const top = 1 - p * (h + gap);
      layout[key] = {title: {text: panel.unit, font: {size: 11.5}}, domain: [top - h, top],
        anchor: 'x', zeroline: true, zerolinecolor: '#bbbbbb', showgrid: true};
      if (fig.liftOff) layout[key].rangemode = 'tozero';
    });
    // a limit far beyond the data (more than 4 times its largest magnitude, e.g. ±135° stops
    // under a few degrees of steering) would squash it: the axis keeps to the data and the
    // nearer limits, and the panel names the limits off its scale
    layout.annotations = [];
    panels.forEach((panel, p) => {
      const range = dataRange[p];
      if (!(range.hi >= range.lo)) return;
      const size = Math.max(Math.abs(range.lo), Math.abs(range.hi), 1e-9);
      let lo = range.lo, hi = range.hi;
      const off = [];
      for (const [q, lt] of limitList) {
        if (q !== p) continue;
        const values = lt.meta.values || lt.y.filter((v) => v !== null);
        const far = values.filter((v) => Math.abs(v) > 4 * size);
        for (const v of values) if (!far.includes(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
        if (far.length > 0) {
          const label = lt.meta.limit === 'motor' ? 'motor limit' : lt.name;
          if (!off.includes(label)) off.push(label);
        }
      }
      if (off.length === 0) return;
      const key = p === 0 ? 'yaxis' : 'yaxis' + (p + 1);
      const pad = 0.06 * Math.max(hi - lo, 1e-9);
      layout[key].range = [lo - pad, hi + pad];
      layout[key].autorange = false;
      layout.annotations.push({text: 'off the scale: ' + off.join(', '), xref: 'paper', x: 1,
        xanchor: 'right', yref: 'paper', y: layout[key].domain[1], yanchor: 'top', showarrow: false,
        font: {size: 10, color: '#444444'}, bgcolor: 'rgba(255,255,255,0.8)', name: 'off-scale'});
    });
    // shade where a wheel is off the ground
    if (fig.liftOff) {
      runs.forEach((run) => {
        const lifted = run.channelMap.get('wheels_lifted');
        if (!lifted) return;
        const t = run.series.t;
        let start = null;
        for (let i = 0; i <= t.length; ++i) {
          const on = i < t.length && lifted.y[i] > 0;
          if (on && start === null) start = t[i];
          if (!on && start !== null) {
            layout.shapes.push({type: 'rect', xref: 'x', yref: 'paper', x0: start, x1: t[i - 1],
              y0: 0, y1: 1, fillcolor: 'rgba(214,39,40,0.12)', line: {width: 0}, layer: 'below',
              name: 'lift'});
            start = null;
          }
        }
      });
    }
    // injected faults (summary.json injected_faults): a solid red line where each began, a
    // dashed one where a monitor caught it, each named at the top of the figure (the detection
    // one line lower, so that the two names do not overlap); a fault the run ended before is
    // not drawn (the faults table lists it)
    runs.forEach((run) => {
      for (const f of run.summary.injected_faults || []) {
        if (f.applied === false) continue;
        const label = f.type + (f.wheel === null ? '' : ' ' + f.wheel);
        const marks = [[f.at_s, label, 'solid', 'fault', 1]];
        if (f.detected_at_s !== null) {
          marks.push([f.detected_at_s, f.monitor + ' (+' + fmt(f.latency_s, 3) + ' s)', 'dash',
            'detected', 0.93]);
        }
        for (const [t, text, dash, name, y] of marks) {
          layout.shapes.push({type: 'line', xref: 'x', yref: 'paper', x0: t, x1: t, y0: 0, y1: 1,
            line: {color: '#d62728', width: 1.5, dash}, name});
          layout.annotations.push({x: t, xref: 'x', y, yref: 'paper', yanchor: 'top', xanchor: 'left',
            text, showarrow: false, font: {size: 10, color: '#d62728'}, name});
        }
      }
    });
    layout.xaxis.domain = [0, 1];
    const div = el('div', {id: 'fig-' + fig.id, class: 'figure', 'data-kind': 'time'});
    if (!pngFigure) {
      container.appendChild(el('div', {class: 'figure-title'}, fig.title));
    }
    container.appendChild(div);
    if (!pngFigure) {
      container.appendChild(el('div', {class: 'caption'}, 'Thesis: ' + fig.thesis +
        '. One colour per wheel' + (multi ? ' (each run its own hue)' : '') +
        '; solid: measured, dashed: targets, dotted: estimates or references; limits from ' +
        'run.json in long dashes (the motor\'s torque–speed limit dash-dot, per wheel over its ' +
        'speed; beyond the top speed, where the motor gives nothing, it holds the top speed\'s ' +
        'value).'));
    }
    if (!pngFigure) layout.shapes.push(cursorShape(currentTime));
    Plotly.newPlot(div, traces, layout, plotConfig());
    figures.push({id: fig.id, title: fig.title, kind: 'time', traces: listed});
    timeDivs.push(div);
    return div;
  }

  function cursorShape(t) {
    return {type: 'line', xref: 'x', yref: 'paper', x0: t, x1: t, y0: 0, y1: 1,
      line: {color: '#444444', width: 1, dash: 'dash'}, name: 'cursor'};
  }

  function plotConfig() {
    return {responsive: !pngFigure, displaylogo: false, staticPlot: !!pngFigure,
      toImageButtonOptions: {format: 'png', scale: 2}};
  }

  // linked time axes: a zoom on one time figure zooms every other
  let syncing = false;
  function linkTimeAxes() {
    for (const div of timeDivs) {
      div.on('plotly_relayout', (ev) => {
        if (syncing) return;
        let update = null;
        if ('xaxis.range[0]' in ev) {
          update = {'xaxis.range': [ev['xaxis.range[0]'], ev['xaxis.range[1]']]};
        } else if (ev['xaxis.range']) {
          update = {'xaxis.range': ev['xaxis.range']};
        } else if (ev['xaxis.autorange']) {
          update = {'xaxis.autorange': true};
        }
        if (!update) return;
        syncing = true;
        Promise.all(timeDivs.filter((d) => d !== div).map((d) => Plotly.relayout(d, update)))
          .finally(() => { syncing = false; });
      });
    }
  }

  // ---------------------------------------------------------------- the speed profile over s
  // A run with `trajectory.speed_profile: fastest` (run.speed_profile, speed_profile.csv): the
  // given speeds, the fastest profile coloured by the limit that binds in each interval (the
  // interval from a point to the next is bound by the point's limit) and the max-velocity curve.
  const limitColours = {user_point: '#17becf', lateral: '#d62728', top_speed: '#9467bd',
    steering_rate: '#ff7f0e', motor: '#2ca02c', brake: '#1f77b4', friction: '#8c564b',
    wheel_load: '#e377c2'};
  const limitLabels = {user_point: "user point's v", lateral: 'lateral limit', top_speed: 'top speed',
    steering_rate: 'steering rate', motor: 'motor', brake: 'brake', friction: 'friction',
    wheel_load: 'wheel load'};
  const profileRuns = () => runs.filter((r) => r.speed_profile);

  // per limit kind present: the polyline of its intervals (runs of points, each with the next
  // point to close it), separated by nulls
  function limitSegments(p) {
    const n = p.s.length;
    const out = new Map();
    let i = 0;
    while (i < n) {
      const k = p.limit[i];
      let j = i;
      while (j + 1 < n && p.limit[j + 1] === k) ++j;
      if (!out.has(k)) out.set(k, {x: [], y: []});
      const seg = out.get(k);
      for (let q = i; q <= Math.min(j + 1, n - 1); ++q) { seg.x.push(p.s[q]); seg.y.push(p.v[q]); }
      seg.x.push(null); seg.y.push(null);
      i = j + 1;
    }
    return out;
  }

  function profileSummary(run) {
    const p = run.speed_profile;
    const parts = [];
    const fastest = fmt(p.duration_s, 4) + ' s';
    if (p.given_duration_s !== null) {
      const gain = 100 * (1 - p.duration_s / p.given_duration_s);
      parts.push('time along the path: given speeds ' + fmt(p.given_duration_s, 4) + ' s, fastest ' +
        fastest + ' (' + (gain >= 0 ? fmt(gain, 3) + ' % less' : fmt(-gain, 3) + ' % more') + ')');
    } else {
      parts.push('time along the path: fastest ' + fastest);
    }
    const shares = p.limit_names.map((name, k) => [name, p.limit_share[k]])
      .filter(([, share]) => share > 0).sort((a, b) => b[1] - a[1]);
    parts.push('binding along ' + fmt(p.length_m, 4) + ' m: ' + shares.map(([name, share]) =>
      (limitLabels[name] || name) + ' ' + (100 * share < 0.1 ? '< 0.1' : fmt(100 * share, 3)) +
      ' %').join(', '));
    return (multi ? run.name + ': ' : '') + parts.join('; ');
  }

  function makeProfileFigure(container) {
    const traces = [];
    const listed = [];
    const shownKinds = new Set();
    runs.forEach((run, r) => {
      const p = run.speed_profile;
      if (!p) return;
      const tag = multi ? run.name + ' · ' : '';
      const group = multi ? run.name : undefined;
      const n = p.s.length;
      traces.push({type: 'scatter', mode: 'lines', name: tag + 'v given', x: p.s, y: p.v_given,
        line: {color: multi ? pathColour(r) : '#888888', width: 1.6,
          dash: 'dash'}, legendgroup: group, meta: {run: r, channel: 'speed_profile.v_given'},
        hovertemplate: 'v given %{y:.4g} m/s<extra></extra>'});
      listed.push({run: r, channel: 'speed_profile.v_given', length: n});
      traces.push({type: 'scatter', mode: 'lines', name: tag + 'v max (max-velocity curve)',
        x: p.s, y: p.v_max, line: {color: multi ? pathColour(r) : '#333333',
          width: 1.2, dash: 'dot'}, legendgroup: group,
        meta: {run: r, channel: 'speed_profile.v_max'},
        hovertemplate: 'v max %{y:.4g} m/s<extra></extra>'});
      listed.push({run: r, channel: 'speed_profile.v_max', length: n});
      for (const [k, seg] of limitSegments(p)) {
        const name = p.limit_names[k];
        // one legend entry per kind: the kind's colour is the same for every run
        const label = multi ? 'fastest v: ' + (limitLabels[name] || name) + ' (' + run.name + ')'
          : 'fastest v: ' + (limitLabels[name] || name);
        traces.push({type: 'scatter', mode: 'lines',
          name: label, x: seg.x, y: seg.y, connectgaps: false,
          line: {color: limitColours[name] || '#000000', width: 3,
            dash: multi ? runDashes[r % runDashes.length] : 'solid'},
          legendgroup: 'limit-' + name, showlegend: multi || !shownKinds.has(name),
          meta: {run: r, channel: 'speed_profile.v', limit: name},
          hovertemplate: 'v %{y:.4g} m/s · ' + (limitLabels[name] || name) + '<extra></extra>'});
        shownKinds.add(name);
        listed.push({run: r, channel: 'speed_profile.v', limit: name, length: seg.x.length});
      }
    });
    if (traces.length === 0) return null;
    const height = pngFigure ? pngHeight : 420;
    const layout = {
      margin: {l: 72, r: 20, t: pngFigure ? 48 : 10, b: 110},
      height, width: pngFigure ? pngWidth : undefined,
      title: pngFigure ? {text: 'Speed profile: given and fastest, and the binding limit — ' +
        data.title, x: 0.01, font: {size: 16}} : undefined,
      showlegend: true,
      legend: {orientation: 'h', x: 0, xanchor: 'left', yanchor: 'top', font: {size: 11},
        y: -60 / (height - (pngFigure ? 48 : 10) - 110)},
      hovermode: 'x unified',
      xaxis: {title: {text: 'arc length s [m]'}, showgrid: true, zeroline: false},
      yaxis: {title: {text: 'speed [m/s]'}, showgrid: true, rangemode: 'tozero'},
      annotations: [],
      font: {family: 'system-ui, DejaVu Sans, sans-serif', size: 12},
      plot_bgcolor: '#ffffff', paper_bgcolor: '#ffffff',
    };
    const lines = profileRuns().map(profileSummary);
    if (pngFigure) {  // the summary line inside the image
      layout.margin.b += 18 * lines.length;
      layout.legend.y = -60 / (height - 48 - layout.margin.b);
      lines.forEach((text, i) => layout.annotations.push({text, xref: 'paper', yref: 'paper',
        x: 0, xanchor: 'left', y: 1, yanchor: 'bottom', yshift: 4 + 16 * (lines.length - 1 - i),
        showarrow: false, font: {size: 11.5, color: '#333333'}}));
      layout.margin.t += 16 * lines.length;
    }
    const div = el('div', {id: 'fig-speed_profile', class: 'figure', 'data-kind': 'profile'});
    if (!pngFigure) {
      container.appendChild(el('div', {class: 'figure-title'},
        'Speed profile: given and fastest, and the binding limit'));
    }
    container.appendChild(div);
    if (!pngFigure) {
      const summary = el('div', {id: 'speed-profile-summary', class: 'profile-summary'});
      for (const text of lines) summary.appendChild(el('p', {}, text));
      container.appendChild(summary);
      container.appendChild(el('div', {class: 'caption'}, 'Over arc length from speed_profile.csv: ' +
        'the given speeds grey dashed, the fastest feasible speed solid in the colour of the ' +
        'limit that sets it, the max-velocity curve dotted (trajectory/speed_profile.h).'));
    }
    Plotly.newPlot(div, traces, layout, plotConfig());
    figures.push({id: 'speed_profile', title: 'Speed profile', kind: 'profile', traces: listed});
    return div;
  }

  // ---------------------------------------------------------------- the path seen from above
  function rectangleAt(g, x, y, yaw) {
    const c = Math.cos(yaw), s = Math.sin(yaw);
    const w = (bx, by) => [x + c * bx - s * by, y + s * bx + c * by];
    const fl = w(g.front, g.left), fr = w(g.front, g.right);
    const rl = w(g.rear, g.left), rr = w(g.rear, g.right);
    return {outline: [fl, rl, rr, fr], front: [fl, fr]};
  }
  function wheelSegments(g, x, y, yaw, deltas) {
    const c = Math.cos(yaw), s = Math.sin(yaw);
    return g.wheels.map((wh, i) => {
      const cx = x + c * wh.x - s * wh.y, cy = y + s * wh.x + c * wh.y;
      const d = yaw + (deltas[i] || 0);
      const dx = Math.cos(d) * g.radius, dy = Math.sin(d) * g.radius;
      return [[cx - dx, cy - dy], [cx + dx, cy + dy]];
    });
  }
  function deltasAt(run, i) {
    return run.geometry.wheels.map((w) => {
      const d = run.frames.delta[w.name];
      return d ? d[i] : 0;
    });
  }
  function pushPolyline(xs, ys, points, close) {
    for (const p of points) { xs.push(p[0]); ys.push(p[1]); }
    if (close) { xs.push(points[0][0]); ys.push(points[0][1]); }
    xs.push(null); ys.push(null);
  }

  // snapshots at regular intervals of distance (about 18 along the path, at least a body length)
  function pathLength(f) {
    let length = 0;
    for (let i = 1; i < f.x.length; ++i) length += Math.hypot(f.x[i] - f.x[i - 1], f.y[i] - f.y[i - 1]);
    return length;
  }
  function snapshotIndices(run, spacingWanted) {
    const f = run.frames;
    const g = run.geometry;
    const length = pathLength(f);
    const spacing = Math.max(spacingWanted || length / 18, 1.6 * (g.front - g.rear));
    const out = [0];
    let since = 0;
    for (let i = 1; i < f.x.length; ++i) {
      since += Math.hypot(f.x[i] - f.x[i - 1], f.y[i] - f.y[i - 1]);
      if (since >= spacing) { out.push(i); since = 0; }
    }
    if (out[out.length - 1] !== f.x.length - 1) out.push(f.x.length - 1);
    if (length < 1e-3) {  // standing still: snapshots in time instead
      out.length = 0;
      for (let k = 0; k <= 8; ++k) out.push(Math.round(k * (f.x.length - 1) / 8));
    }
    return out;
  }

  const robotTraceIndex = [];  // per run: index of the first animated trace in the path figure
  let pathDiv = null;

  // the detail view: a window around where the lateral acceleration peaks (else the middle)
  function detailWindow() {
    const run = runs.find((r) => r.frames);
    if (!run) return null;
    const f = run.frames;
    let t = f.t[Math.floor(f.t.length / 2)];
    const ay = run.channelMap.get('ay');
    if (ay) {
      let best = -1;
      ay.y.forEach((v, i) => { if (v !== null && Math.abs(v) > best) { best = Math.abs(v); t = run.series.t[i]; } });
    }
    const i = lowerBound(f.t, t);
    const xs = f.x.filter((v) => v !== null), ys = f.y.filter((v) => v !== null);
    const span = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
    const body = run.geometry.front - run.geometry.rear;
    const half = Math.max(0.2 * span, 5 * body);
    return {x: [f.x[i] - half, f.x[i] + half], y: f.y[i], spacing: 2 * half / 14};
  }

  // on the page: as tall as the path's extent needs at equal scales, within 340–640 px
  function pathHeight(container) {
    const xs = [], ys = [];
    for (const run of runs) {
      if (!run.frames) continue;
      xs.push(...run.frames.x.filter((v) => v !== null));
      ys.push(...run.frames.y.filter((v) => v !== null));
    }
    if (xs.length === 0) return 480;
    const dx = Math.max(...xs) - Math.min(...xs) + 4, dy = Math.max(...ys) - Math.min(...ys) + 4;
    const width = Math.max(600, (container.clientWidth || 1200) - 90);
    return Math.round(Math.min(640, Math.max(340, width * dy / dx + 150)));
  }

  function makePathFigure(container, detail) {
    const win = detail ? detailWindow() : null;
    const traces = [];
    const listed = [];
    // the track: lane lines and cones
    const track = runs.map((r) => r.description && r.description.track).find((t) => t);
    if (track) {
      const lx = [], ly = [];
      for (const l of track.lanes) {
        pushPolyline(lx, ly, [[l.x_start_m, l.y_left_m], [l.x_end_m, l.y_left_m]], false);
        pushPolyline(lx, ly, [[l.x_start_m, l.y_right_m], [l.x_end_m, l.y_right_m]], false);
      }
      // the cone lines: the lanes' boundaries the footprint must stay within (cones_hit)
      traces.push({type: 'scatter', mode: 'lines', name: 'cone lines (lane boundaries)', x: lx,
        y: ly, line: {color: '#ff7f0e', width: 1.5}, hoverinfo: 'skip', meta: {limit: 'cones'}});
      traces.push({type: 'scatter', mode: 'markers', name: 'cones',
        x: track.cones.map((c) => c.x_m), y: track.cones.map((c) => c.y_m),
        marker: {symbol: 'triangle-up', size: 9, color: '#ff7f0e', line: {color: '#7f3f00', width: 1}}});
    }
    runs.forEach((run, r) => {
      const tag = multi ? run.name + ' · ' : '';
      if (run.reference) {
        const ix = [], iy = [], ux = [], uy = [];
        run.reference.x.forEach((x, i) => {
          if (run.reference.user_point[i]) { ux.push(x); uy.push(run.reference.y[i]); }
          else { ix.push(x); iy.push(run.reference.y[i]); }
        });
        traces.push({type: 'scatter', mode: 'markers', name: tag + 'intermediate points', x: ix, y: iy,
          marker: {color: '#000000', size: 2.5}, meta: {run: r, channel: 'reference'}});
        traces.push({type: 'scatter', mode: 'markers', name: tag + 'user points', x: ux, y: uy,
          marker: {color: '#1f4fd6', size: 9, symbol: 'circle', line: {color: '#0b2a80', width: 1}}});
      }
      if (!run.frames) return;
      const f = run.frames;
      traces.push({type: 'scatter', mode: 'lines', name: tag + 'driven path (CoG)', x: f.x, y: f.y,
        line: {color: pathColour(r), width: 2}, meta: {run: r, channel: 'path'}});
      listed.push({run: r, channel: 'path', length: f.x.length});
      // robot snapshots: outline, green front edge, wheels at their steering angles
      const ox = [], oy = [], gx = [], gy = [], wx = [], wy = [];
      for (const i of snapshotIndices(run, win ? win.spacing : null)) {
        const rect = rectangleAt(run.geometry, f.x[i], f.y[i], f.yaw[i]);
        pushPolyline(ox, oy, rect.outline, true);
        pushPolyline(gx, gy, rect.front, false);
        for (const seg of wheelSegments(run.geometry, f.x[i], f.y[i], f.yaw[i], deltasAt(run, i))) {
          pushPolyline(wx, wy, seg, false);
        }
      }
      traces.push({type: 'scatter', mode: 'lines', name: tag + 'robot (every ' + 'few m)', x: ox, y: oy,
        line: {color: multi ? runColour(r) : '#555555', width: 1}, hoverinfo: 'skip',
        legendgroup: 'snap' + r, meta: {run: r, robot: 'outline'}});
      traces.push({type: 'scatter', mode: 'lines', name: tag + 'front edge', x: gx, y: gy,
        line: {color: '#00a000', width: 3}, hoverinfo: 'skip', legendgroup: 'snap' + r});
      traces.push({type: 'scatter', mode: 'lines', name: tag + 'wheels (steering angle)', x: wx, y: wy,
        line: {color: multi ? 'hsl(' + runHue(r) + ', 80%, 22%)' : '#111111', width: 3},
        hoverinfo: 'skip', legendgroup: 'snap' + r, meta: {run: r, robot: 'wheels'}});
    });
    // the animated robot of each run (not in the PNG: the snapshots tell the story there)
    if (!pngFigure) {
      runs.forEach((run, r) => {
        if (!run.frames) return;
        const tag = multi ? run.name + ' · ' : '';
        robotTraceIndex[r] = traces.length;
        traces.push({type: 'scatter', mode: 'lines', name: tag + 'robot at t', x: [], y: [],
          fill: 'toself', fillcolor: runFill(r), line: {color: multi ? runColour(r) : '#1f77b4', width: 2},
          hoverinfo: 'skip', meta: {run: r, channel: 'robot'}});
        traces.push({type: 'scatter', mode: 'lines', name: tag + 'front edge at t', x: [], y: [],
          line: {color: '#00c000', width: 4}, hoverinfo: 'skip', showlegend: false,
          meta: {run: r, channel: 'robot_front'}});
        traces.push({type: 'scatter', mode: 'lines', name: tag + 'wheels at t', x: [], y: [],
          line: {color: '#000000', width: 4}, hoverinfo: 'skip', showlegend: false,
          meta: {run: r, channel: 'robot_wheels'}});
        traces.push({type: 'scatter', mode: 'markers', name: tag + 'CoG at t', x: [], y: [],
          marker: {color: multi ? runColour(r) : '#1f77b4', size: 8, symbol: 'x'}, showlegend: false,
          meta: {run: r, channel: 'robot_cog'}});
      });
    }
    const layoutHeight = pngFigure ? pngHeight : pathHeight(container);
    const layout = {
      margin: {l: 64, r: 20, t: 48, b: 110},
      height: layoutHeight,
      width: pngFigure ? pngWidth : undefined,
      title: pngFigure ? {text: 'Position seen from above' + (detail ? ' (detail)' : '') + ' — ' +
        data.title, x: 0.01, font: {size: 16}} : undefined,
      xaxis: {title: {text: 'x [m]'}, zeroline: false, showgrid: true,
        range: win ? win.x : undefined, autorange: win ? false : true},
      yaxis: {title: {text: 'y [m]'}, zeroline: false, showgrid: true, scaleanchor: 'x',
        scaleratio: 1},
      legend: {orientation: 'h', yanchor: 'top', font: {size: 11}, y: -62 / (layoutHeight - 48 - 110)},
      hovermode: 'closest',
      font: {family: 'system-ui, DejaVu Sans, sans-serif', size: 12},
      plot_bgcolor: '#ffffff', paper_bgcolor: '#ffffff',
    };
    const div = el('div', {id: detail ? 'fig-path_detail' : 'fig-path', class: 'figure',
      'data-kind': 'path'});
    container.appendChild(div);
    if (!pngFigure) {
      container.appendChild(el('div', {class: 'caption'}, 'Thesis: Fig. 3.19, 3.22, 4.42, 4.48, ' +
        '4.58, 4.70, 4.71, 4.73, 4.80, 4.85. Driven path red, user points blue, intermediate ' +
        'points black, the robot with its front edge green and the wheels at their steering ' +
        'angles; cones orange.'));
    }
    Plotly.newPlot(div, traces, layout, plotConfig());
    if (detail) return;
    figures.push({id: 'path', title: 'Position seen from above', kind: 'path', traces: listed});
    pathDiv = div;
  }

  // ---------------------------------------------------------------- animation
  const tMin = Math.min(...runs.map((r) => r.series.t[0]));
  const tMax = Math.max(...runs.map((r) => r.series.t[r.series.t.length - 1]));
  const slider = document.getElementById('time-slider');
  const readout = document.getElementById('time-readout');
  let pending = null;

  function robotAt(run, t) {
    const f = run.frames;
    const i = lowerBound(f.t, t);
    return {i, row: f.row[i], t: f.t[i], x: f.x[i], y: f.y[i], yaw: f.yaw[i]};
  }

  function drawTime(t, skipCursors) {
    currentTime = t;
    readout.textContent = 't = ' + t.toFixed(3) + ' s';
    if (pathDiv) {
      const xs = [], ys = [], idx = [];
      runs.forEach((run, r) => {
        if (robotTraceIndex[r] === undefined) return;
        const p = robotAt(run, t);
        const rect = rectangleAt(run.geometry, p.x, p.y, p.yaw);
        const ox = [], oy = [], gx = [], gy = [], wx = [], wy = [];
        pushPolyline(ox, oy, rect.outline, true);
        pushPolyline(gx, gy, rect.front, false);
        for (const seg of wheelSegments(run.geometry, p.x, p.y, p.yaw, deltasAt(run, p.i))) {
          pushPolyline(wx, wy, seg, false);
        }
        xs.push(ox, gx, wx, [p.x]);
        ys.push(oy, gy, wy, [p.y]);
        const k = robotTraceIndex[r];
        idx.push(k, k + 1, k + 2, k + 3);
      });
      if (idx.length > 0) Plotly.restyle(pathDiv, {x: xs, y: ys}, idx);
    }
    if (!skipCursors) moveCursors(t);
  }

  // the cursor on every time plot (a relayout each: while playing only a few times a second)
  function moveCursors(t) {
    for (const div of timeDivs) {
      const shapes = (div.layout.shapes || []).map((s) => (s.name === 'cursor' ? cursorShape(t) : s));
      Plotly.relayout(div, {shapes});
    }
  }

  function setTime(t, skipCursors) {
    t = Math.min(tMax, Math.max(tMin, t));
    slider.value = String(t);
    drawTime(t, skipCursors);
  }

  // one chain of animation frames at a time (a new Play ends the previous chain)
  let playing = false, lastStamp = null, playToken = 0, lastCursorStamp = 0;
  function frame(stamp, token) {
    if (!playing || token !== playToken) return;
    if (lastStamp !== null) {
      const speed = Number(document.getElementById('play-speed').value);
      let t = currentTime + (stamp - lastStamp) / 1000 * speed;
      if (t >= tMax) { t = tMax; stop(); }
      const cursors = !playing || stamp - lastCursorStamp > 250;
      if (cursors) lastCursorStamp = stamp;
      setTime(t, !cursors);
    }
    lastStamp = stamp;
    if (playing) requestAnimationFrame((s) => frame(s, token));
  }
  function stop() {
    playing = false;
    moveCursors(currentTime);
    document.getElementById('play-button').textContent = 'Play';
  }

  function buildPlayer() {
    slider.min = String(tMin);
    slider.max = String(tMax);
    slider.step = 'any';
    slider.value = String(tMin);
    slider.addEventListener('input', () => {
      if (pending !== null) return;
      pending = requestAnimationFrame(() => {
        pending = null;
        drawTime(Number(slider.value));
      });
    });
    document.getElementById('play-button').addEventListener('click', () => {
      if (playing) { stop(); return; }
      if (currentTime >= tMax) setTime(tMin);
      playing = true;
      lastStamp = null;
      const token = ++playToken;
      document.getElementById('play-button').textContent = 'Pause';
      requestAnimationFrame((s) => frame(s, token));
    });
  }

  // ---------------------------------------------------------------- any channel
  function buildChannelExplorer() {
    const select = document.getElementById('channel-select');
    const names = [...new Set(runs.flatMap((r) => r.series.channels.map((c) => c.name)))];
    for (const n of names) {
      const unit = runs.map((r) => r.channelMap.get(n)).find((c) => c).unit;
      select.appendChild(el('option', {value: n}, n + (unit ? ' [' + unit + ']' : '')));
    }
    const div = document.getElementById('fig-channel');
    const draw = () => {
      const n = select.value;
      const traces = [];
      runs.forEach((run, r) => {
        const c = run.channelMap.get(n);
        if (!c) return;
        traces.push({type: 'scatter', mode: 'lines', name: run.name + ' · ' + n, x: run.series.t,
          y: c.y, line: {width: 1.4, color: multi ? pathColour(r) : runColour(r)}});
      });
      const unit = runs.map((r) => r.channelMap.get(n)).find((c) => c).unit;
      Plotly.react(div, traces, {margin: {l: 70, r: 20, t: 10, b: 48}, height: 300,
        xaxis: {title: {text: 't [s]'}}, yaxis: {title: {text: n + ' [' + (unit || '-') + ']'}},
        showlegend: true, plot_bgcolor: '#ffffff', paper_bgcolor: '#ffffff'}, plotConfig());
    };
    select.addEventListener('change', draw);
    if (names.length > 0) draw();
  }

  // ---------------------------------------------------------------- assemble
  function figureSet() {
    const closed = runs.some((r) => r.kind === 'closed_loop');
    return closed ? closedLoopFigures : openLoopFigures;
  }

  // draws figure `id` alone into `target` (PNG mode); false when the report has no such figure
  function drawPngFigure(id, target) {
    if (id === 'path' || id === 'path_detail') {
      makePathFigure(target, id === 'path_detail');
      return true;
    }
    if (id === 'speed_profile') return !!makeProfileFigure(target);
    const fig = figureSet().find((f) => f.id === id);
    return !!fig && !!makeTimeFigure(fig, target);
  }

  // the PNG export: every figure of the batch drawn, rendered to a PNG data URL and removed
  async function renderPngBatch(started) {
    const out = document.querySelector('main');
    for (const id of pngBatch) {
      pngFigure = id;
      const target = el('div', {class: 'png-target'});
      out.appendChild(target);
      const drawn = drawPngFigure(id, target);
      const div = drawn ? target.querySelector('.js-plotly-plot') : null;
      if (div) {
        const url = await Plotly.toImage(div, {format: 'png', width: pngWidth, height: pngHeight});
        Plotly.purge(div);
        out.appendChild(el('pre', {class: 'png-out', 'data-figure': id}, url));
      } else {
        out.appendChild(el('pre', {class: 'png-error', 'data-figure': id},
          'no figure "' + id + '" in this report'));
        console.error('omnisteer report: no figure ' + id);
      }
      target.remove();
    }
    finish(started);
  }

  function main() {
    const started = performance.now();
    if (pngBatch) {
      document.body.classList.add('png-mode');
      renderPngBatch(started).catch((e) => {
        document.querySelector('main').appendChild(el('pre', {class: 'png-error',
          'data-figure': pngFigure}, 'the figure could not be rendered: ' + e));
        console.error('omnisteer report: ' + e);
      });
      return;
    }
    if (pngFigure) {
      document.body.classList.add('png-mode');
      const target = el('div', {id: 'png-target'});
      document.querySelector('main').appendChild(target);
      if (!drawPngFigure(pngFigure, target)) {
        target.appendChild(el('p', {id: 'png-error'}, 'no figure "' + pngFigure + '" in this report'));
        console.error('omnisteer report: no figure ' + pngFigure);
      }
    } else {
      // first what a reader sees on opening; then the time plots one at a time, so the page
      // shows and answers while the rest is drawn
      buildHeader();
      buildVerdict();
      makePathFigure(document.getElementById('path-figures'));
      buildPlayer();
      setTime(tMin);
      window.omnisteerReport.firstViewMs = performance.now();
      const box = document.getElementById('time-figures');
      const queue = figureSet().map((fig) => {
        const slot = el('div', {class: 'figure-slot', 'data-figure': fig.id});
        box.appendChild(slot);
        return [fig, slot];
      });
      // the speed profile (over s, not linked to the time axes) first: it has its own section
      if (profileRuns().length > 0) {
        const section = document.getElementById('profile-section');
        section.hidden = false;
        queue.unshift([null, document.getElementById('profile-figures')]);
      }
      const next = () => {
        if (queue.length > 0) {
          const [fig, slot] = queue.shift();
          if (fig) makeTimeFigure(fig, slot); else makeProfileFigure(slot);
          setTimeout(next, 0);
          return;
        }
        linkTimeAxes();
        buildChannelExplorer();
        finish(started);
      };
      setTimeout(next, 0);
      return;
    }
    finish(started);
  }

  function finish(started) {
    window.omnisteerReport.renderMs = performance.now() - started;
    window.omnisteerReport.readyMs = performance.now();  // since the navigation started
    window.omnisteerReport.ready = true;
    document.body.setAttribute('data-ready', '1');
  }

  window.omnisteerReport = {data, figures, setTime, time: () => currentTime, ready: false,
    figureIds: () => figures.map((f) => f.id)};
  main();
})();
