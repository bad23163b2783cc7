// The front explorer of a suspopt report: reads the JSON in #explorer-data (each study's
// front as its file's header and lines, the chosen points, W, command hints) and draws a
// scatter plot and parallel coordinates of the front; hover shows a design, click selects
// it, dragging on an axis keeps a range. Nothing is fetched.
(function () {
  'use strict';
  var SVG = 'http://www.w3.org/2000/svg';
  var source = document.getElementById('explorer-data');
  var root = document.getElementById('explorer');
  if (!source || !root) return;
  root.hidden = false;
  var data = JSON.parse(source.textContent);
  var $ = function (id) { return document.getElementById(id); };

  data.studies.forEach(function (st) {
    st.values = st.rows.map(function (line) { return line.split(',').map(Number); });
    st.lo = st.header.map(function (_, c) {
      return Math.min.apply(null, st.values.map(function (r) { return r[c]; }));
    });
    st.hi = st.header.map(function (_, c) {
      return Math.max.apply(null, st.values.map(function (r) { return r[c]; }));
    });
    st.chosenAt = {};
    st.chosen.forEach(function (p) { if (p.row !== null) st.chosenAt[p.row] = p; });
  });

  var state = { study: null, x: 0, y: 1, brushes: {}, selected: null, axes: [] };

  // Numbers as the tables show them: five significant digits.
  function fmt(v) {
    if (v === null || !isFinite(v)) return '–';
    var a = Math.abs(v);
    if (a !== 0 && (a >= 1e6 || a < 1e-4)) return v.toExponential(4);
    return String(Number(v.toPrecision(5)));
  }
  function el(tag, attrs, parent) {
    var e = document.createElementNS(SVG, tag);
    Object.keys(attrs).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (parent) parent.appendChild(e);
    return e;
  }
  function text(parent, x, y, s, anchor, size) {
    var t = el('text', { x: x, y: y, 'text-anchor': anchor || 'middle', 'font-size': size || 12 }, parent);
    t.textContent = s;
    return t;
  }
  function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); }
  function name(st, c) { return st.header[c] + (st.units[c] ? ' [' + st.units[c] + ']' : ''); }

  function kept(st, r) {
    var row = st.values[r];
    return Object.keys(state.brushes).every(function (c) {
      var b = state.brushes[c];
      return row[c] >= b[0] && row[c] <= b[1];
    });
  }

  // A linear scale from [lo, hi] (padded) to pixels [a, b].
  function scale(lo, hi, a, b) {
    var pad = hi > lo ? 0.05 * (hi - lo) : 0.5 * Math.abs(lo) || 0.5;
    lo -= pad; hi += pad;
    return function (v) { return a + (v - lo) / (hi - lo) * (b - a); };
  }

  function drawScatter() {
    var st = state.study, svg = $('ex-scatter');
    clear(svg);
    var W = +svg.getAttribute('width'), H = +svg.getAttribute('height');
    var L = 70, R = 16, T = 12, B = 44;
    var xs = scale(st.lo[state.x], st.hi[state.x], L, W - R);
    var ys = scale(st.lo[state.y], st.hi[state.y], H - B, T);
    el('rect', { x: L, y: T, width: W - L - R, height: H - T - B, fill: 'none', stroke: '#999' }, svg);
    text(svg, (L + W - R) / 2, H - 8, name(st, state.x));
    var yl = text(svg, 14, (T + H - B) / 2, name(st, state.y));
    yl.setAttribute('transform', 'rotate(-90 14 ' + (T + H - B) / 2 + ')');
    [0, 0.5, 1].forEach(function (f) {
      var vx = st.lo[state.x] + f * (st.hi[state.x] - st.lo[state.x]);
      var vy = st.lo[state.y] + f * (st.hi[state.y] - st.lo[state.y]);
      text(svg, xs(vx), H - B + 16, fmt(vx), 'middle', 11);
      text(svg, L - 4, ys(vy) + 4, fmt(vy), 'end', 11);
    });
    var shown = 0;
    st.values.forEach(function (row, r) {
      var on = kept(st, r), p = st.chosenAt[r];
      if (on) shown += 1;
      var c = el('circle', {
        cx: xs(row[state.x]), cy: ys(row[state.y]), r: p ? 6 : 3.5,
        fill: on ? (p ? p.colour : data.colours.front) : '#e4e4e4',
        'data-row': r, 'class': 'ex-point' + (on ? '' : ' ex-out')
      }, svg);
      if (r === state.selected) {
        c.setAttribute('stroke', '#000');
        c.setAttribute('stroke-width', 2.5);
      }
    });
    st.chosen.forEach(function (p) {
      if (p.row === null || !kept(st, p.row)) return;
      var row = st.values[p.row];
      text(svg, xs(row[state.x]) + 8, ys(row[state.y]) - 7, p.label, 'start', 11);
    });
    // W where both axes are values W has; at the edge when it lies off them.
    var wx = st.w[state.x], wy = st.w[state.y];
    if (wx !== null && wy !== null) {
      var px = Math.min(Math.max(xs(wx), L + 6), W - R - 6), py = Math.min(Math.max(ys(wy), T + 6), H - B - 6);
      var off = px !== xs(wx) || py !== ys(wy);
      el('circle', { cx: px, cy: py, r: 6, fill: data.colours.W, 'class': 'ex-w' }, svg);
      text(svg, px - 8, py - 8, off ? 'W (' + fmt(wx) + ', ' + fmt(wy) + '), off the axes' : 'W', 'end', 11);
    }
    $('ex-count').textContent = shown + ' of ' + st.values.length + ' designs shown';
    $('ex-count').setAttribute('data-shown', shown);
  }

  function drawParallel() {
    var st = state.study, svg = $('ex-parallel');
    clear(svg);
    var W = +svg.getAttribute('width'), H = +svg.getAttribute('height');
    var T = 34, B = 30, axes = state.axes, n = axes.length;
    var gap = (W - 80) / Math.max(n - 1, 1);
    var ax = function (k) { return 40 + k * gap; };
    var ys = axes.map(function (c) { return scale(st.lo[c], st.hi[c], H - B, T); });
    var line = function (row) {
      return axes.map(function (c, k) { return ax(k) + ',' + ys[k](row[c]); }).join(' ');
    };
    st.values.forEach(function (row, r) {
      if (kept(st, r) && !st.chosenAt[r] && r !== state.selected) {
        el('polyline', { points: line(row), fill: 'none', stroke: '#bbb', 'stroke-opacity': 0.5 }, svg);
      }
    });
    st.values.forEach(function (row, r) {
      var p = st.chosenAt[r];
      if (p && kept(st, r)) el('polyline', { points: line(row), fill: 'none', stroke: p.colour, 'stroke-width': 2.5 }, svg);
    });
    if (state.selected !== null) {
      el('polyline', { points: line(st.values[state.selected]), fill: 'none', stroke: '#000', 'stroke-width': 2 }, svg);
    }
    axes.forEach(function (c, k) {
      var x = ax(k);
      el('line', { x1: x, x2: x, y1: T, y2: H - B, stroke: '#444' }, svg);
      text(svg, x, T - 18, st.header[c], 'middle', 11);
      text(svg, x, T - 5, fmt(st.hi[c]), 'middle', 10);
      text(svg, x, H - B + 14, fmt(st.lo[c]), 'middle', 10);
      var b = state.brushes[c];
      if (b) {
        var y0 = ys[k](b[1]), y1 = ys[k](b[0]);
        el('rect', { x: x - 7, y: y0, width: 14, height: y1 - y0, fill: '#1f77b4', 'fill-opacity': 0.3, stroke: '#1f77b4' }, svg);
      }
      var hit = el('rect', { x: x - 12, y: T, width: 24, height: H - B - T, fill: 'transparent', 'class': 'ex-axis', 'data-col': c, cursor: 'ns-resize' }, svg);
      hit.addEventListener('mousedown', function (e) { startBrush(e, c, ys[k], svg); });
    });
  }

  // Dragging along an axis keeps the designs within the dragged range; a click clears it.
  function startBrush(e, c, y, svg) {
    e.preventDefault();
    var box = svg.getBoundingClientRect();
    var st = state.study;
    var invert = function (py) {
      var a = y(st.lo[c]), b = y(st.hi[c]);
      return st.lo[c] + (py - a) / (b - a) * (st.hi[c] - st.lo[c]);
    };
    var from = e.clientY - box.top;
    function move(ev) {
      var to = ev.clientY - box.top;
      if (Math.abs(to - from) < 3) return;
      var a = invert(from), b = invert(to);
      state.brushes[c] = [Math.min(a, b), Math.max(a, b)];
      redraw();
    }
    function up(ev) {
      window.removeEventListener('mousemove', move);
      window.removeEventListener('mouseup', up);
      if (Math.abs(ev.clientY - box.top - from) < 3) delete state.brushes[c];
      redraw();
    }
    window.addEventListener('mousemove', move);
    window.addEventListener('mouseup', up);
  }

  function listBrushes() {
    var st = state.study, box = $('ex-brushes');
    clear(box);
    Object.keys(state.brushes).forEach(function (c) {
      var b = state.brushes[c], s = document.createElement('span');
      s.className = 'ex-brush';
      s.setAttribute('data-col', st.header[c]);
      s.setAttribute('data-lo', b[0]);
      s.setAttribute('data-hi', b[1]);
      s.textContent = st.header[c] + ' ∈ [' + fmt(b[0]) + ', ' + fmt(b[1]) + ']';
      box.appendChild(s);
    });
  }

  // The static front figures of the study: faded where a brush leaves designs out, the
  // kept ones and the selected one drawn over them.
  function drawOverlays() {
    data.studies.forEach(function (st) {
      st.overlays.forEach(function (o) {
        var fig = document.getElementById(o.figure), svg = fig && fig.querySelector('svg');
        if (!svg) return;
        var old = svg.querySelector('g.ex-overlay');
        if (old) old.parentNode.removeChild(old);
        if (st !== state.study) return;
        var g = el('g', { 'class': 'ex-overlay' }, svg);
        var cx = st.header.indexOf(o.x), cy = st.header.indexOf(o.y);
        var px = function (v) { return o.map.x[2] + (v - o.map.x[0]) / (o.map.x[1] - o.map.x[0]) * (o.map.x[3] - o.map.x[2]); };
        var py = function (v) { return o.map.y[2] + (v - o.map.y[0]) / (o.map.y[1] - o.map.y[0]) * (o.map.y[3] - o.map.y[2]); };
        if (Object.keys(state.brushes).length) {
          el('rect', { x: o.map.x[2], y: o.map.y[3], width: o.map.x[3] - o.map.x[2], height: o.map.y[2] - o.map.y[3], fill: '#fff', 'fill-opacity': 0.75 }, g);
          st.values.forEach(function (row, r) {
            if (kept(st, r)) el('circle', { cx: px(row[cx]), cy: py(row[cy]), r: 3, fill: '#333' }, g);
          });
        }
        if (state.selected !== null) {
          var row = st.values[state.selected];
          el('circle', { cx: px(row[cx]), cy: py(row[cy]), r: 9, fill: 'none', stroke: '#000', 'stroke-width': 2.5, 'class': 'ex-selected-mark' }, g);
        }
      });
    });
  }

  function tip(e, r) {
    var st = state.study, row = st.values[r], t = $('ex-tip'), p = st.chosenAt[r];
    var html = '<b>design ' + (r + 1) + ' of ' + st.values.length + (p ? ' (' + p.label + ')' : '') + '</b><table>';
    st.header.forEach(function (h, c) {
      if (c === st.variables.length) html += '<tr><td colspan="2"><hr></td></tr>';
      html += '<tr data-col="' + h + '"><th>' + name(st, c) + '</th><td>' + fmt(row[c]) + '</td></tr>';
    });
    t.innerHTML = html + '</table>';
    t.hidden = false;
    t.style.left = (e.pageX + 14) + 'px';
    t.style.top = (e.pageY + 14) + 'px';
  }

  function commandLine(st, row, flags) {
    var parts = ['suspopt', flags.command];
    st.variables.forEach(function (v, c) { parts.push('--' + v.replace(/_/g, '-'), st.rows[row].split(',')[c]); });
    if (flags.flags) parts.push(flags.flags);
    return parts.join(' ');
  }

  function box(label, id, value) {
    var rows = value.split('\n').reduce(function (n, l) { return n + Math.max(1, Math.ceil(l.length / 120)); }, 0);
    return '<div class="ex-copy"><label for="' + id + '">' + label + '</label><textarea id="' + id + '" readonly rows="' + Math.min(rows, 8) + '">' +
      value.replace(/&/g, '&amp;').replace(/</g, '&lt;') + '</textarea><button type="button" data-copy="' + id + '">copy</button></div>';
  }

  function select(r) {
    var st = state.study;
    state.selected = r;
    redraw();
    var row = st.values[r], p = st.chosenAt[r], out = $('ex-selected');
    var html = '<h3>Selected: design ' + (r + 1) + ' of ' + st.name + (p ? ' — ' + p.label : '') + '</h3>';
    html += '<table id="ex-metrics"><tr><th>column</th><th>this design</th><th>W</th><th>vs W</th></tr>';
    st.header.forEach(function (h, c) {
      var w = st.w[c];
      var d = w ? (100 * (row[c] / w - 1)).toFixed(1) + ' %' : '';
      html += '<tr data-col="' + h + '"><td>' + name(st, c) + '</td><td>' + fmt(row[c]) + '</td><td>' + fmt(w) + '</td><td>' + d + '</td></tr>';
    });
    html += '</table>';
    data.commands.evaluate.forEach(function (hint, k) {
      html += box('suspopt evaluate ' + hint.what, 'ex-cmd' + (k ? '-' + k : ''), commandLine(st, r, { command: 'evaluate', flags: hint.flags }));
    });
    html += box('CSV row (the header of ' + st.file + ')', 'ex-csv', st.header.join(',') + '\n' + st.rows[r]);
    if (/study\.toml/.test(html)) html += box('study.toml', 'ex-config', data.commands.config);
    var figs = p ? p.figures : [];
    if (figs.length) {
      html += '<p>The study directory holds the response of ' + p.label + ' against W:</p><div id="ex-response"></div>';
    } else {
      var rsp = data.commands.response;
      html += '<p id="ex-response-note">The response of this design is not stored in the study directory (only the chosen points\' are shown in the figures). ' +
        rsp.what.charAt(0).toUpperCase() + rsp.what.slice(1) + ' is written by:</p>' + box('command', 'ex-response-cmd', commandLine(st, r, rsp));
    }
    out.innerHTML = html;
    figs.forEach(function (f) {
      var src = document.getElementById(f);
      if (src) $('ex-response').appendChild(src.querySelector('svg').cloneNode(true));
    });
  }

  function redraw() {
    drawScatter();
    drawParallel();
    listBrushes();
    drawOverlays();
  }

  function options(sel, st, chosen) {
    clear(sel);
    st.header.forEach(function (h, c) {
      var o = document.createElement('option');
      o.value = c; o.textContent = h; o.selected = c === chosen;
      sel.appendChild(o);
    });
  }

  function useStudy(k) {
    var st = data.studies[k];
    state = { study: st, x: st.header.indexOf(st.objectives[0]), y: st.header.indexOf(st.objectives[1]), brushes: {}, selected: null, axes: [] };
    st.objectives.forEach(function (o) { state.axes.push(st.header.indexOf(o)); });
    st.variables.forEach(function (_, c) { state.axes.push(c); });
    options($('ex-x'), st, state.x);
    options($('ex-y'), st, state.y);
    var axes = $('ex-axes');
    axes.innerHTML = 'axes: ';
    st.header.forEach(function (h, c) {
      var l = document.createElement('label'), i = document.createElement('input');
      i.type = 'checkbox'; i.checked = state.axes.indexOf(c) >= 0; i.value = c;
      i.addEventListener('change', function () {
        state.axes = [];
        axes.querySelectorAll('input').forEach(function (b) { if (b.checked) state.axes.push(+b.value); });
        Object.keys(state.brushes).forEach(function (b) { if (state.axes.indexOf(+b) < 0) delete state.brushes[b]; });
        redraw();
      });
      l.appendChild(i); l.appendChild(document.createTextNode(h + ' '));
      axes.appendChild(l);
    });
    $('ex-selected').innerHTML = '<p>No design selected.</p>';
    redraw();
  }

  var studySel = $('ex-study');
  data.studies.forEach(function (st, k) {
    var o = document.createElement('option');
    o.value = k; o.textContent = st.name;
    studySel.appendChild(o);
  });
  studySel.addEventListener('change', function () { useStudy(+studySel.value); });
  $('ex-x').addEventListener('change', function () { state.x = +this.value; redraw(); });
  $('ex-y').addEventListener('change', function () { state.y = +this.value; redraw(); });
  $('ex-clear').addEventListener('click', function () { state.brushes = {}; redraw(); });
  var scatter = $('ex-scatter');
  scatter.addEventListener('mousemove', function (e) {
    var r = e.target.getAttribute('data-row');
    if (r === null) { $('ex-tip').hidden = true; return; }
    tip(e, +r);
  });
  scatter.addEventListener('mouseleave', function () { $('ex-tip').hidden = true; });
  scatter.addEventListener('click', function (e) {
    var r = e.target.getAttribute('data-row');
    if (r !== null) select(+r);
  });
  $('ex-selected').addEventListener('click', function (e) {
    var id = e.target.getAttribute('data-copy');
    if (!id) return;
    var area = $(id);
    area.select();
    var done = function () { e.target.textContent = 'copied'; };
    if (navigator.clipboard && window.isSecureContext) {
      navigator.clipboard.writeText(area.value).then(done, function () { document.execCommand('copy'); done(); });
    } else {
      document.execCommand('copy');
      done();
    }
  });
  useStudy(0);
})();
