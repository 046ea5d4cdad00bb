// omnisteer sweep report: draws the sweep embedded in #omnisteer-data (see
// omnisteer/report/sweep_page.h for the data layout and docs/report.md, "Sweep reports").
//
// window.omnisteerReport = {data, kind: 'sweep', ready, setAxes({x, y, colour}), axes(),
// scatter()} is what the browser test reads: scatter() lists the drawn traces with their points.
(function () {
  'use strict';

  const data = JSON.parse(document.getElementById('omnisteer-data').textContent);
  const columns = data.columns;
  const rows = data.rows;
  const role = (r) => columns.findIndex((c) => c.role === r);
  const idCol = role('run_id');
  const statusCol = role('status');
  const reasonCol = role('reason');
  // `#png=scatter&w=<px>&h=<px>`: draw the scatter plot alone at that size (for a screenshot);
  // `#pngs=scatter&w=<px>&h=<px>`: draw it and put it as a PNG data URL into
  // <pre class="png-out" data-figure="scatter"> (the PNG export, as in report.js)
  const hashValue = (key) => (new RegExp('[#&]' + key + '=([A-Za-z0-9_.,-]+)')
    .exec(window.location.hash) || [])[1] || null;
  const pngBatch = hashValue('pngs') ? hashValue('pngs').split(',').filter((f) => f) : null;
  const pngFigure = pngBatch ? pngBatch[0] : hashValue('png');
  const pngWidth = Number(hashValue('w')) || window.innerWidth;
  const pngHeight = Number(hashValue('h')) || window.innerHeight;

  const passed = (row) => row[statusCol] === 'passed';
  const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f',
    '#bcbd22', '#17becf', '#d62728'];

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function fmt(v, digits) {
    if (v === null || v === undefined || v === '') return '–';
    if (typeof v !== 'number') return String(v);
    if (Number.isInteger(v)) return String(v);
    return v.toPrecision(digits || 5).replace(/\.?0+(e|$)/, '$1');
  }
  function label(i) {
    const c = columns[i];
    return c.name + (c.unit ? ' [' + c.unit + ']' : '');
  }
  const numericCols = columns.map((c, i) => i).filter((i) => columns[i].numeric);

  // ---------------------------------------------------------------- header and facts
  function buildHeader() {
    const s = data.sweep;
    document.getElementById('report-title').textContent = 'omnisteer sweep report: ' + data.title;
    document.getElementById('report-meta').textContent = s.finished + ' of ' + s.run_count +
      ' runs finished, ' + s.failed + ' did not pass · varied: ' +
      (s.varied.length ? s.varied.join(', ') : 'nothing') + ' · folder ' + data.folder;
    const table = el('table', {id: 'facts-table'});
    const statuses = Object.entries(s.by_status).map(([k, n]) => k + ' ' + n).join(', ');
    const facts = [
      ['runs', String(s.run_count), 'run-count'],
      ['finished', String(s.finished), 'finished'],
      ...(s.from_records > 0 ? [['of them from their run records (not yet in results.csv: ' +
        'the sweep was killed or is still running)', String(s.from_records), 'from-records']] : []),
      ['failed (status other than passed)', String(s.failed), 'failed'],
      ['not run yet', String(s.missing), 'missing'],
      ['rows by status', statuses || '–', 'by-status'],
      ['varied keys', s.varied.map((k, i) => label(columns.findIndex((c) => c.name === k)))
        .join(', ') || '–', 'varied'],
      ['fingerprint', s.fingerprint || '–', 'fingerprint'],
    ];
    for (const [name, value, key] of facts) {
      const tr = el('tr', {'data-key': key});
      tr.appendChild(el('td', {}, name));
      const td = el('td', {}, value);
      if (key === 'failed') td.className = s.failed > 0 ? 'bad' : 'good';
      if (key === 'missing' && s.missing > 0) td.className = 'warn';
      tr.appendChild(td);
      table.appendChild(tr);
    }
    document.getElementById('facts').appendChild(table);
    document.getElementById('report-footer').textContent = 'Written by ' + data.generator +
      ' from sweep.json and results.csv. Values as in results.csv (SI units, angles in radians ' +
      'unless the name says otherwise).';
  }

  // ---------------------------------------------------------------- scatter plot
  const scatterDiv = document.getElementById('fig-scatter');
  const xSelect = document.getElementById('x-select');
  const ySelect = document.getElementById('y-select');
  const colourSelect = document.getElementById('colour-select');
  // colour: a varied key other than the one on x (the third quantity of the plot), else passed /
  // not passed; whatever the colour, a run that did not pass is a cross
  const defaultColour = () => {
    const other = data.sweep.varied.map((k) => columns.findIndex((c) => c.name === k))
      .find((i) => i >= 0 && i !== data.default_x && i !== data.default_y);
    return other === undefined ? 'passfail' : other;
  };
  let axes = {x: data.default_x, y: data.default_y, colour: defaultColour()};

  // the command that reruns run `id` alone (`omnisteer sweep … --export N`, docs/sweeps.md)
  const shellWord = (w) => (/^[A-Za-z0-9_./+=:,@%-]+$/.test(w) ? w
    : "'" + w.replace(/'/g, "'\\''") + "'");
  function rerunCommand(id) {
    const file = data.sweep.sweep_file ? shellWord(data.sweep.sweep_file) : 'SWEEP.yaml';
    return 'omnisteer sweep ' + file + ' --export ' + id + ' > run_' + id + '.yaml && ' +
      'omnisteer run run_' + id + '.yaml';
  }

  function hoverText(row, x, y, colour) {
    const lines = ['run ' + row[idCol] + ' · ' + row[statusCol],
      columns[x].name + ' = ' + fmt(row[x], 6), columns[y].name + ' = ' + fmt(row[y], 6)];
    if (typeof colour === 'number' && colour !== x && colour !== y) {
      lines.push(columns[colour].name + ' = ' + fmt(row[colour], 6));
    }
    for (const k of data.sweep.varied) {
      const i = columns.findIndex((c) => c.name === k);
      if (i !== x && i !== y && i !== colour) lines.push(k + ' = ' + fmt(row[i], 6));
    }
    if (!passed(row) && row[reasonCol]) lines.push('reason: ' + String(row[reasonCol]).slice(0, 120));
    lines.push('click: its row (#run-' + row[idCol] + ') and rerun command');
    return lines.join('<br>');
  }

  // the traces for axes {x, y, colour}: only rows with a number on both axes
  function scatterTraces(a) {
    const shown = rows.filter((r) => typeof r[a.x] === 'number' && typeof r[a.y] === 'number');
    const marker = {size: 9, line: {color: '#ffffff', width: 0.5}};
    const trace = (name, list, extra) => Object.assign({
      type: 'scatter', mode: 'markers', name: name + ' (' + list.length + ')',
      x: list.map((r) => r[a.x]), y: list.map((r) => r[a.y]),
      text: list.map((r) => hoverText(r, a.x, a.y, a.colour)), hoverinfo: 'text',
      customdata: list.map((r) => r[idCol]),
      meta: {group: name, runs: list.map((r) => r[idCol])},
    }, extra);
    const symbols = (list) => list.map((r) => (passed(r) ? 'circle' : 'x'));
    const traces = [];
    if (a.colour === 'passfail') {
      traces.push(trace('passed', shown.filter(passed),
        {marker: Object.assign({}, marker, {color: '#1b7f3b'})}));
      traces.push(trace('not passed', shown.filter((r) => !passed(r)),
        {marker: Object.assign({}, marker, {color: '#b3261e', symbol: 'x', size: 10})}));
    } else if (columns[a.colour].numeric) {
      const has = shown.filter((r) => typeof r[a.colour] === 'number');
      const none = shown.filter((r) => typeof r[a.colour] !== 'number');
      traces.push(trace('runs', has, {marker: Object.assign({}, marker, {
        color: has.map((r) => r[a.colour]), colorscale: 'Viridis', showscale: true,
        symbol: symbols(has), size: has.map((r) => (passed(r) ? 9 : 11)),
        colorbar: {title: {text: label(a.colour), side: 'right'}, thickness: 14}})}));
      if (none.length > 0) {
        traces.push(trace('no ' + columns[a.colour].name, none,
          {marker: Object.assign({}, marker, {color: '#aaaaaa', symbol: symbols(none)})}));
      }
    } else {
      const groups = new Map();
      for (const r of shown) {
        const k = r[a.colour] === '' ? '(empty)' : String(r[a.colour]);
        if (!groups.has(k)) groups.set(k, []);
        groups.get(k).push(r);
      }
      [...groups.keys()].sort().forEach((k, i) => traces.push(trace(k, groups.get(k),
        {marker: Object.assign({}, marker, {color: palette[i % palette.length],
          symbol: symbols(groups.get(k))})})));
    }
    return {traces: traces.filter((t) => t.x.length > 0), shown: shown.length};
  }

  function drawScatter() {
    if (axes.x === null || axes.y === null) {
      scatterDiv.textContent = 'No numeric column to plot.';
      return;
    }
    const {traces, shown} = scatterTraces(axes);
    const layout = {
      margin: {l: 78, r: 30, t: pngFigure ? 48 : 16, b: 60},
      height: pngFigure ? pngHeight : 520,
      width: pngFigure ? pngWidth : undefined,
      title: pngFigure ? {text: label(axes.y) + ' over ' + label(axes.x) + ' — sweep ' +
        data.title, x: 0.01, font: {size: 16}} : undefined,
      xaxis: {title: {text: label(axes.x)}, zeroline: false, showgrid: true},
      yaxis: {title: {text: label(axes.y)}, zeroline: false, showgrid: true},
      hovermode: 'closest', showlegend: true,
      legend: {orientation: 'h', y: 1.02, yanchor: 'bottom', x: 0, font: {size: 12}},
      font: {family: 'system-ui, DejaVu Sans, sans-serif', size: 12},
      plot_bgcolor: '#ffffff', paper_bgcolor: '#ffffff',
    };
    // in the image the legend goes under the plot (a colour scale takes the right-hand side)
    if (pngFigure) {
      layout.margin.b = 96;
      layout.legend = {orientation: 'h', x: 0, y: -48 / (pngHeight - 48 - 96), yanchor: 'top',
        font: {size: 12}};
    }
    Plotly.newPlot(scatterDiv, traces, layout, {displaylogo: false, responsive: !pngFigure,
      staticPlot: !!pngFigure, toImageButtonOptions: {format: 'png', scale: 2}});
    // (Plotly.newPlot drops the listeners of the plot it replaces: bound again each time)
    if (!pngFigure) {
      scatterDiv.on('plotly_click', (ev) => {
        const point = ev && ev.points && ev.points[0];
        if (point && point.customdata !== undefined) goToRun(point.customdata);
      });
    }
    const left = rows.length - shown;
    const caption = document.getElementById('scatter-caption');
    if (caption) {
      caption.textContent = shown + ' of ' + rows.length + ' runs drawn' + (left > 0 ? '; ' + left +
        ' without a number for ' + columns[axes.x].name + ' or ' + columns[axes.y].name +
        ' (e.g. a rejected variant) are in the table only' : '') + '. Hover a point for its run, ' +
        'click it for its row in the table (with the command that reruns it)' +
        (axes.colour !== 'passfail' ? '; a cross: the run did not pass' : '') + '.';
    }
  }

  function buildScatterControls() {
    for (const i of numericCols) {
      xSelect.appendChild(el('option', {value: String(i)}, label(i)));
      ySelect.appendChild(el('option', {value: String(i)}, label(i)));
    }
    colourSelect.appendChild(el('option', {value: 'passfail'}, 'passed / not passed'));
    columns.forEach((c, i) => {
      if (i === idCol || i === reasonCol) return;
      colourSelect.appendChild(el('option', {value: String(i)}, label(i)));
    });
    if (axes.x !== null) xSelect.value = String(axes.x);
    if (axes.y !== null) ySelect.value = String(axes.y);
    colourSelect.value = String(axes.colour);
    const changed = () => {
      axes = {x: Number(xSelect.value), y: Number(ySelect.value),
        colour: colourSelect.value === 'passfail' ? 'passfail' : Number(colourSelect.value)};
      drawScatter();
    };
    for (const s of [xSelect, ySelect, colourSelect]) s.addEventListener('change', changed);
  }

  function setAxes(a) {
    axes = Object.assign({}, axes, a);
    xSelect.value = String(axes.x);
    ySelect.value = String(axes.y);
    colourSelect.value = String(axes.colour);
    drawScatter();
  }

  // ---------------------------------------------------------------- the table
  // The rows are drawn a page at a time (a table of 10⁴ runs × 60 columns takes the browser
  // seconds to lay out): the first `pageRows` in the current order, then all on request.
  const pageRows = 500;
  let sortState = {col: idCol, dir: 1};
  let order = rows.map((r, i) => i);
  let showAll = rows.length <= pageRows;
  const failedOnly = document.getElementById('failed-only');

  function compare(a, b, col) {
    const u = a[col], v = b[col];
    if (typeof u === 'number' && typeof v === 'number') return u - v;
    return String(u).localeCompare(String(v));
  }

  function rowElement(row) {
    const id = row[idCol];
    const tr = el('tr', {'data-run': String(id), id: 'run-' + id});
    if (!passed(row)) tr.className = 'failed';
    row.forEach((v, i) => {
      const td = document.createElement('td');
      const cls = [];
      if (typeof v === 'number') cls.push('num');
      if (i === statusCol) cls.push(passed(row) ? 'good' : 'bad');
      if (i === reasonCol) cls.push('reason');
      if (cls.length) td.className = cls.join(' ');
      if (i === idCol) {
        td.appendChild(el('a', {href: '#run-' + id, class: 'run-link'}, String(v)));
      } else {
        td.textContent = i === reasonCol || i === statusCol ? String(v) : fmt(v, 6);
      }
      tr.appendChild(td);
    });
    const rerun = el('td', {class: 'rerun'});
    rerun.appendChild(el('code', {}, rerunCommand(id)));
    tr.appendChild(rerun);
    tr.rowData = row;
    return tr;
  }

  function renderRows() {
    const list = failedOnly.checked ? order.filter((i) => !passed(rows[i])) : order;
    const shown = showAll ? list : list.slice(0, pageRows);
    const body = document.createElement('tbody');
    for (const i of shown) body.appendChild(rowElement(rows[i]));
    const table = document.getElementById('results-table');
    table.replaceChild(body, table.tBodies[0]);
    document.getElementById('table-count').textContent = (shown.length < list.length
      ? 'showing the first ' + shown.length + ' of ' : '') + list.length + ' rows';
    const button = document.getElementById('show-all');
    button.hidden = shown.length === list.length;
    button.textContent = 'Show all ' + list.length + ' rows';
  }

  function buildTable() {
    const table = el('table', {id: 'results-table'});
    const thead = el('thead');
    const head = el('tr');
    columns.forEach((c, i) => {
      const th = el('th', {'data-col': String(i), title: 'sort by ' + c.name}, label(i));
      th.addEventListener('click', () => sortBy(i));
      head.appendChild(th);
    });
    head.appendChild(el('th', {class: 'rerun', title: data.sweep.sweep_file ? 'run it alone'
      : 'this folder was written before sweep.json named its sweep file: put in the sweep file'},
    'rerun (from the folder the sweep ran in)'));
    thead.appendChild(head);
    table.appendChild(thead);
    table.appendChild(el('tbody'));
    document.getElementById('table-box').appendChild(table);
    failedOnly.addEventListener('change', renderRows);
    document.getElementById('show-all').addEventListener('click', () => {
      showAll = true;
      renderRows();
    });
    renderRows();
    markSort();
  }

  // the row of run `id` shown (the filter and the page of rows lifted if need be), marked and
  // scrolled to: the target of a click on its scatter point and of a `#run-N` address
  function goToRun(id) {
    const index = rows.findIndex((r) => r[idCol] === id);
    if (index < 0) return false;
    if (failedOnly.checked && passed(rows[index])) failedOnly.checked = false;
    if (!showAll && order.indexOf(index) >= pageRows) showAll = true;
    renderRows();
    const tr = document.getElementById('run-' + id);
    if (!tr) return false;
    for (const old of document.querySelectorAll('#results-table tr.linked')) old.classList.remove('linked');
    tr.classList.add('linked');
    if (window.location.hash !== '#run-' + id) history.replaceState(null, '', '#run-' + id);
    tr.scrollIntoView({block: 'center'});
    return true;
  }

  function markSort() {
    for (const th of document.querySelectorAll('#results-table th[data-col]')) {
      const i = Number(th.getAttribute('data-col'));
      if (i === sortState.col) th.setAttribute('aria-sort', sortState.dir > 0 ? 'ascending' : 'descending');
      else th.removeAttribute('aria-sort');
    }
  }

  // sorts by column `col` (`dir` 1 ascending, -1 descending; default: the other way on the
  // same column, else ascending); empty cells last in either direction, ties by run id
  function sortBy(col, dir) {
    sortState = {col, dir: dir || (sortState.col === col ? -sortState.dir : 1)};
    const empty = (v) => v === null || v === undefined || v === '';
    order.sort((p, q) => {
      const a = rows[p], b = rows[q];
      if (empty(a[col]) !== empty(b[col])) return empty(a[col]) ? 1 : -1;
      return (empty(a[col]) ? 0 : sortState.dir * compare(a, b, col)) || a[idCol] - b[idCol];
    });
    renderRows();
    markSort();
  }

  // ---------------------------------------------------------------- assemble
  // the PNG export of the batch (only the scatter plot is a figure of this page)
  async function renderPngBatch() {
    const out = document.querySelector('main');
    for (const id of pngBatch) {
      if (id === 'scatter') {
        const target = el('div', {class: 'png-target'});
        out.appendChild(target);
        target.appendChild(scatterDiv);
        drawScatter();
        if (scatterDiv.data) {
          const url = await Plotly.toImage(scatterDiv,
            {format: 'png', width: pngWidth, height: pngHeight});
          out.appendChild(el('pre', {class: 'png-out', 'data-figure': id}, url));
          continue;
        }
      }
      out.appendChild(el('pre', {class: 'png-error', 'data-figure': id},
        id === 'scatter' ? 'no numeric column to plot' : 'no figure "' + id + '" in this report'));
      console.error('omnisteer report: no figure ' + id);
    }
  }

  function main() {
    const started = performance.now();
    if (pngBatch) {
      document.body.classList.add('png-mode');
      renderPngBatch().catch((e) => {
        document.querySelector('main').appendChild(el('pre', {class: 'png-error',
          'data-figure': pngFigure}, 'the figure could not be rendered: ' + e));
        console.error('omnisteer report: ' + e);
      });
    } else if (pngFigure) {
      document.body.classList.add('png-mode');
      const target = el('div', {id: 'png-target'});
      document.querySelector('main').appendChild(target);
      if (pngFigure === 'scatter') {
        target.appendChild(scatterDiv);
        drawScatter();
      } else {
        target.appendChild(el('p', {id: 'png-error'}, 'no figure "' + pngFigure + '" in this report'));
        console.error('omnisteer report: no figure ' + pngFigure);
      }
    } else {
      buildHeader();
      buildScatterControls();
      drawScatter();
      buildTable();
      const target = /^#run-(\d+)$/.exec(window.location.hash);
      if (target) goToRun(Number(target[1]));
      window.addEventListener('hashchange', () => {
        const m = /^#run-(\d+)$/.exec(window.location.hash);
        if (m) goToRun(Number(m[1]));
      });
    }
    window.omnisteerReport.renderMs = performance.now() - started;
    window.omnisteerReport.readyMs = performance.now();
    window.omnisteerReport.ready = true;
    document.body.setAttribute('data-ready', '1');
  }

  window.omnisteerReport = {
    data, kind: 'sweep', ready: false, setAxes, sortBy, goToRun, rerunCommand,
    axes: () => Object.assign({}, axes),
    scatter: () => (scatterDiv.data || []).map((t) => ({name: t.meta.group, runs: t.meta.runs,
      x: t.x.slice(), y: t.y.slice()})),
  };
  main();
})();
