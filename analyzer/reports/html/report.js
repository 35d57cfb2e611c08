(function () {
'use strict';
var D = JSON.parse(document.getElementById('tierlint-data').textContent);
var M = D.models, IN = D.inputs, F = D.files;
var BOUND = {alu: 'ALU', tex: 'texture', varying: 'varying'};
var LETTER = {alu: 'A', tex: 'T', varying: 'V'};
var SEV_RANK = {error: 3, warning: 2, note: 1};
var TIER_ORDER = {low: 0, mid: 1, high: 2};

var S = {
  tier: 'all', filter: '', sortCol: null, sortDir: 1,
  input: -1, model: 0, scale: 'shared', onlyCost: false,
  severity: 'all', rule: 'all'
};
for (var k0 = 0; k0 < IN.length; k0++) if (scoresOf(k0)) { S.input = k0; break; }
if (S.input < 0 && IN.length) S.input = 0;
(function readHash() {
  var h = (location.hash || '').replace(/^#/, '');
  h.split('&').forEach(function (kv) {
    var p = kv.split('=');
    if (p[0] === 'input' && IN[+p[1]]) S.input = +p[1];
    if (p[0] === 'model') M.forEach(function (m, i) { if (m.id === decodeURIComponent(p[1])) S.model = i; });
    if (p[0] === 'scale' && (p[1] === 'model' || p[1] === 'shared')) S.scale = p[1];
    if (p[0] === 'tier') S.tier = p[1];
    if (p[0] === 'lines' && p[1] === 'cost') S.onlyCost = true;
  });
})();

function $(id) { return document.getElementById(id); }
function el(tag, attrs) {
  var e = document.createElement(tag);
  setAttrs(e, attrs);
  for (var i = 2; i < arguments.length; i++) append(e, arguments[i]);
  return e;
}
function sv(tag, attrs) {
  var e = document.createElementNS('http://www.w3.org/2000/svg', tag);
  setAttrs(e, attrs);
  for (var i = 2; i < arguments.length; i++) append(e, arguments[i]);
  return e;
}
function setAttrs(e, attrs) {
  if (!attrs) return;
  Object.keys(attrs).forEach(function (k) {
    var v = attrs[k];
    if (v === null || v === undefined || v === false) return;
    if (k === 'text') e.textContent = v;
    else if (k.slice(0, 2) === 'on') e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? '' : String(v));
  });
}
function append(e, kid) {
  if (kid === null || kid === undefined || kid === false) return;
  if (Array.isArray(kid)) { kid.forEach(function (c) { append(e, c); }); return; }
  e.appendChild(kid instanceof Node ? kid : document.createTextNode(String(kid)));
}
function fmt(x, d) {
  if (x === null || x === undefined || !isFinite(x)) return '\u2013';
  return Number(x).toFixed(d === undefined ? 1 : d);
}
function fmtSmart(x) {
  if (x === null || x === undefined || !isFinite(x)) return '\u2013';
  var a = Math.abs(x);
  return a >= 100 ? x.toFixed(0) : a >= 10 ? x.toFixed(1) : x.toFixed(2);
}
function pct(share) { return share === null || share === undefined ? '\u2013' : Math.round(share * 100) + '%'; }
function plural(n, one, many) { return n + ' ' + (n === 1 ? one : (many || one + 's')); }
// Paths are shown below the folder all of them share (the header names it).
var PREFIX = (function () {
  var parts = null;
  F.forEach(function (f) {
    var dirs = f.path.split('/').slice(0, -1);
    if (parts === null) { parts = dirs; return; }
    var n = 0;
    while (n < parts.length && n < dirs.length && parts[n] === dirs[n]) n++;
    parts = parts.slice(0, n);
  });
  return parts && parts.length ? parts.join('/') + '/' : '';
})();
function fileOf(i) { return F[i] ? F[i].path.slice(PREFIX.length) : '?'; }
function label(k) {
  var inp = IN[k];
  return fileOf(inp.file) + (inp.variant ? ' [' + inp.variant + ']' : '');
}
function scoresOf(k) {
  var inp = IN[k];
  if (inp.scores) return inp.scores;
  if (inp.same_as !== undefined && IN[inp.same_as] && IN[inp.same_as].scores) return IN[inp.same_as].scores;
  return null;
}
function visibleModels() {
  var out = [];
  M.forEach(function (m, i) { if (S.tier === 'all' || m.tier === S.tier) out.push(i); });
  return out;
}
function bucket(budget) {
  if (!budget) return 'bn';
  var s = budget.frame_share;
  return s <= 0.5 ? 'b0' : s <= 0.75 ? 'b1' : s <= 1 ? 'b2' : s <= 1.5 ? 'b3' : s <= 3 ? 'b4' : 'b5';
}
function regText(sc) {
  var r = sc.registers, o = sc.occupancy;
  return fmt(r.peak, 0) + (r.unit === 'vec4' ? 'v' : 's') + (r.spills ? '!' : '') +
         (o.threads ? ' ' + o.threads + '/' + o.max_threads : '');
}
function scoreSentence(m, sc, stage) {
  var L = sc.longest, b = sc.budget, r = sc.registers, o = sc.occupancy;
  var per = stage === 'vertex' ? 'vertex' : 'fragment';
  var s = M[m].id + ': ' + (sc.unsupported ? 'cannot run the shader as written (' + sc.unsupported +
          '); as a port: ' : '') + fmt(L.total, 2) + ' cycles per ' + per + ' on the longest path, ' +
          BOUND[L.bound] + '-bound; ';
  var t = b && b.target && b.target.width ? ' at ' + b.target.width + '\u00d7' + b.target.height + ', ' + b.target.fps +
          ' fps, ' + b.target.overdraw + '\u00d7 overdraw' : '';
  s += b ? pct(b.frame_share) + ' of the ' + M[m].tier + '-tier budget (' + fmt(b.available, 1) +
           ' cycles available' + t + '; ' + (b.pass ? 'within it' : 'over it') + ')'
         : 'no budget (' + (stage || 'this') + ' stage)';
  s += '; ' + fmt(r.peak, 0) + ' ' + r.unit + ' registers' + (r.spills ? ' (spills past ' + fmt(r.file, 0) + ')' : '');
  if (o.threads) s += '; ' + o.threads + ' of ' + o.max_threads + ' threads in flight';
  if (!sc.longest_exact) s += '; a loop has an unknown trip count (one iteration counted)';
  return s;
}
function keepFocus(fn) {
  var a = document.activeElement, id = a && a.id;
  fn();
  if (id && $(id) && document.activeElement !== $(id)) $(id).focus();
}
function selectEl(id, labelText, options, value, onchange) {
  var s = el('select', {id: id, onchange: function () { onchange(s.value); }});
  options.forEach(function (o) {
    if (o.group) {
      var g = el('optgroup', {label: o.group});
      o.options.forEach(function (x) { g.appendChild(el('option', {value: x.value, selected: String(x.value) === String(value)}, x.text)); });
      s.appendChild(g);
    } else {
      s.appendChild(el('option', {value: o.value, selected: String(o.value) === String(value)}, o.text));
    }
  });
  return el('label', null, labelText, s);
}
function tierOptions() {
  return [{value: 'all', text: 'all tiers'}, {value: 'low', text: 'low'}, {value: 'mid', text: 'mid'}, {value: 'high', text: 'high'}];
}
function modelOptions() {
  var groups = {};
  M.forEach(function (m, i) { (groups[m.tier] = groups[m.tier] || []).push({value: i, text: m.id + ' \u2013 ' + m.name}); });
  return Object.keys(groups).sort(function (a, b) { return (TIER_ORDER[a] || 0) - (TIER_ORDER[b] || 0); })
    .map(function (t) { return {group: t + ' tier', options: groups[t]}; });
}

// ---- header --------------------------------------------------------------
function renderHeader() {
  var files = {};
  IN.forEach(function (i) { files[i.file] = 1; });
  var parts = [plural(Object.keys(files).length, 'shader file'), plural(IN.length, 'variant'),
               plural(M.length, 'GPU model')];
  if (D.linted) parts.push(plural(D.findings.length, 'finding'));
  if (D.baseline) parts.push('baseline ' + D.baseline);
  if (PREFIX) parts.push('paths below ' + PREFIX);
  $('subtitle').textContent = 'tierlint ' + (D.tool.version || '') + ' \u2013 ' + parts.join(', ');
}

// ---- overview ------------------------------------------------------------
function renderOverview() {
  var sec = $('overview');
  sec.setAttribute('aria-labelledby', 'overview-h');
  append(sec, [
    el('h2', {id: 'overview-h'}, 'Overview: variants \u00d7 GPU models'),
    el('p', {class: 'lead'}, 'Each cell: cycles per fragment (per vertex for vertex shaders) on the longest path on one core, ' +
       'the bound unit (A = ALU, T = texture, V = varyings); below it the share of the tier budget and ' +
       'registers (v = vec4, s = scalar; ! = spills) / threads in flight. The colour is the share of the tier budget ' +
       '(grey: no budget, e.g. vertex shaders). Click a column header to sort, a shader to open it.'),
    el('div', {class: 'controls'},
       selectEl('tier-filter', 'Tier:', tierOptions(), S.tier, function (v) { S.tier = v; keepFocus(rerenderForTier); }),
       el('label', null, 'Filter shaders:', el('input', {type: 'search', id: 'shader-filter', value: S.filter,
          placeholder: 'part of a path or variant', oninput: function (e) { S.filter = e.target.value; keepFocus(renderMatrix); }}))),
    swatchLegend(),
    el('div', {class: 'scroll', id: 'matrix'})
  ]);
  renderMatrix();
}
function rerenderForTier() { renderMatrix(); renderShaderBody(); renderBaseline(); }
function swatchLegend() {
  var items = [['b0', '\u2264 50% of budget'], ['b1', '\u2264 75%'], ['b2', '\u2264 100%'], ['b3', '\u2264 150%'],
               ['b4', '\u2264 300%'], ['b5', '> 300%'], ['bn', 'no budget'],
               ['nr', '\u2715 cannot run it (ES version, cube LOD)']];
  return el('div', {class: 'swatches', 'aria-hidden': 'true'}, items.map(function (it) {
    return el('span', null, el('span', {class: 'swatch ' + it[0]}), it[1]);
  }));
}
function renderMatrix() {
  var box = $('matrix');
  box.textContent = '';
  var vis = visibleModels();
  var rows = [];
  var needle = S.filter.toLowerCase();
  IN.forEach(function (inp, k) { if (!needle || label(k).toLowerCase().indexOf(needle) >= 0) rows.push(k); });
  if (S.sortCol !== null) {
    rows.sort(function (a, b) {
      var va, vb;
      if (S.sortCol === -1) { va = label(a); vb = label(b); return (va < vb ? -1 : va > vb ? 1 : a - b) * S.sortDir; }
      var sa = scoresOf(a), sb = scoresOf(b);
      va = sa && sa[S.sortCol] ? sa[S.sortCol].longest.total : null;
      vb = sb && sb[S.sortCol] ? sb[S.sortCol].longest.total : null;
      if (va === null && vb === null) return a - b;
      if (va === null) return 1;
      if (vb === null) return -1;
      return (va - vb) * S.sortDir || a - b;
    });
  }
  function sortHeader(col, content, extra) {
    var state = S.sortCol === col ? (S.sortDir > 0 ? 'ascending' : 'descending') : 'none';
    return el('th', {scope: 'col', 'aria-sort': state},
      el('button', {class: 'sort', id: 'sort-' + col, type: 'button',
        'aria-label': 'sort by ' + (col === -1 ? 'shader' : M[col].id),
        onclick: function () {
          if (S.sortCol === col) S.sortDir = -S.sortDir; else { S.sortCol = col; S.sortDir = 1; }
          keepFocus(renderMatrix);
        }}, content), extra);
  }
  var head = el('tr', null, sortHeader(-1, 'Shader [variant]'), el('th', {scope: 'col'}, 'stage'),
    vis.map(function (m) { return sortHeader(m, M[m].id, el('span', {class: 'tier'}, M[m].tier)); }));
  var body = el('tbody');
  rows.forEach(function (k) {
    var inp = IN[k], sc = scoresOf(k);
    var tr = el('tr', {'data-input': k});
    tr.appendChild(el('th', {scope: 'row', class: 'rowh'},
      el('button', {class: 'link', type: 'button', onclick: function () { selectInput(k, null); }}, label(k)),
      inp.identical_to !== undefined ? el('span', {class: 'tier'}, 'same code as [' + (inp.identical_to || 'no keyword') + ']') : null));
    tr.appendChild(el('td', null, inp.stage ? inp.stage.slice(0, 4) : ''));
    if (!sc) {
      var diag = inp.diagnostics && inp.diagnostics[0];
      tr.appendChild(el('td', {class: 'bad', colspan: Math.max(1, vis.length)},
        inp.status + (diag ? ': ' + diag.message : '')));
    } else {
      vis.forEach(function (m) {
        var s = sc[m];
        if (!s) { tr.appendChild(el('td', {class: 'cell bn'}, '\u2013')); return; }
        var L = s.longest, b = s.budget;
        var text = scoreSentence(m, s, inp.stage);
        tr.appendChild(el('td', {class: 'cell ' + (s.unsupported ? 'nr' : bucket(b)) + (inp.scores ? '' : ' same'), title: text,
            'data-model': M[m].id, 'data-share': b ? b.frame_share : ''},
          el('span', {'aria-hidden': 'true'},
            el('span', {class: 'n'}, fmt(L.total, 1)), ' ', LETTER[L.bound] || '?', s.unsupported ? ' \u2715' : '', el('br'),
            el('span', {class: 'sub'}, s.unsupported ? 'cannot run' : (b ? pct(b.frame_share) : '\u2013') + ' \u00b7 ' + regText(s))),
          el('span', {class: 'sr'}, text)));
      });
    }
    body.appendChild(tr);
  });
  var table = el('table', {class: 'matrix', id: 'matrix-table'},
    el('caption', {class: 'sr'}, 'Cycles per variant and GPU model'), el('thead', null, head), body);
  box.appendChild(table);
  if (!rows.length) box.appendChild(el('p', {class: 'note'}, 'No shader matches the filter.'));
}

// ---- shader view ---------------------------------------------------------
function filesWithInputs() {
  var seen = {}, out = [];
  IN.forEach(function (inp) { if (!seen[inp.file]) { seen[inp.file] = 1; out.push(inp.file); } });
  return out;
}
function renderShader() {
  var sec = $('shader');
  sec.textContent = '';
  sec.setAttribute('aria-labelledby', 'shader-h');
  append(sec, [el('h2', {id: 'shader-h'}, 'Shader: per-line heat map and per-model plots'),
               el('div', {class: 'controls', id: 'shader-controls'}), el('div', {id: 'shader-body'})]);
  renderShaderControls();
  renderShaderBody();
}
function renderShaderControls() {
  var box = $('shader-controls');
  box.textContent = '';
  if (S.input < 0) return;
  var cur = IN[S.input];
  var fileOpts = filesWithInputs().map(function (f) { return {value: f, text: fileOf(f)}; });
  var variantOpts = [];
  IN.forEach(function (inp, k) { if (inp.file === cur.file) variantOpts.push({value: k, text: inp.variant || '(no keyword)'}); });
  append(box, [
    selectEl('shader-file', 'Shader:', fileOpts, cur.file, function (v) {
      for (var k = 0; k < IN.length; k++) if (IN[k].file === +v) { S.input = k; break; }
      keepFocus(function () { renderShaderControls(); renderShaderBody(); });
    }),
    selectEl('shader-variant', 'Variant:', variantOpts, S.input, function (v) { S.input = +v; keepFocus(renderShaderBody); }),
    selectEl('heat-model', 'Heat map on:', modelOptions(), S.model, function (v) { S.model = +v; keepFocus(renderShaderBody); }),
    selectEl('heat-scale', 'Colour scale:', [{value: 'shared', text: 'hottest line on any model'},
      {value: 'model', text: 'hottest line on this model'}], S.scale, function (v) { S.scale = v; keepFocus(renderShaderBody); }),
    el('label', null, el('input', {type: 'checkbox', id: 'only-cost', checked: S.onlyCost,
      onchange: function (e) { S.onlyCost = e.target.checked; keepFocus(renderShaderBody); }}), 'only lines with cost or findings')
  ]);
}
function relevantFindings(inp) {
  return D.findings.filter(function (f) {
    var inInput = f.file === inp.file || (f.inputs || []).indexOf(inp.file) >= 0;
    var inVariant = !f.variants || !f.variants.length || f.variants.indexOf(inp.variant) >= 0;
    return inInput && inVariant;
  });
}
function renderShaderBody() {
  var box = $('shader-body');
  if (!box) return;
  box.textContent = '';
  if (S.input < 0) { box.appendChild(el('p', null, 'The report has no inputs.')); return; }
  var k = S.input, inp = IN[k], scores = scoresOf(k), m = S.model;
  var sc = scores ? scores[m] : null;
  var head = el('div', {class: 'summary', id: 'shader-summary'});
  append(head, el('div', null, el('b', null, label(k)), ' \u2013 ', inp.stage, ', ', inp.language,
    inp.status !== 'ok' ? ', status ' + inp.status : '',
    inp.identical_to !== undefined ? ', preprocesses to the same code as [' + (inp.identical_to || 'no keyword') + ']' : ''));
  if (sc) {
    append(head, el('div', null, scoreSentence(m, sc, inp.stage) + '.'));
    var T = sc.total;
    append(head, el('div', null, 'All emitted code (every branch; what the heat map shows): ALU ' + fmt(T.alu, 2) +
      ' (simple ' + fmt(T.alu_simple, 2) + ', complex ' + fmt(T.alu_complex, 2) + '), TEX ' + fmt(T.tex, 2) +
      ', varyings ' + fmt(T.varying, 2) + ' cycles.'));
    var ln = inp.lanes;
    if (ln && ln.computed) append(head, el('div', null, 'Vector lanes: ' + ln.used + ' of ' + ln.computed +
      ' computed components used' + (ln.vec4_utilisation !== undefined ? ', vec4 utilisation ' + Math.round(ln.vec4_utilisation * 100) + '%' : '') +
      (ln.packable_pairs ? ', ' + plural(ln.packable_pairs, 'packable pair') : '') + '.'));
    if (inp.hazards && inp.hazards.length) append(head, el('div', null, plural(inp.hazards.length, 'FP16 hazard') +
      ' (marked 16 in the gutter).'));
  } else if (scores) {
    append(head, el('div', null, M[m].id + ' did not score this input.'));
  }
  box.appendChild(head);
  if (inp.diagnostics && inp.diagnostics.length) {
    box.appendChild(el('ul', {class: 'diags'}, inp.diagnostics.map(function (d) {
      return el('li', null, fileOf(d.file) + ':' + d.line + ': ' + d.severity + ': ' + d.message);
    })));
  }
  if (scores) {
    box.appendChild(el('div', {class: 'plots'}, stackedBars(k), ratioChart(k)));
    box.appendChild(heatTables(k));
  }
  box.appendChild(keywordTable(inp.file));
}

function heatMax(scores, lines) {
  var max = 0;
  scores.forEach(function (s, m) {
    if (!s || (S.scale === 'model' && m !== S.model)) return;
    for (var i = 0; i < lines.length; i++) max = Math.max(max, s.heat.alu[i] + s.heat.tex[i]);
  });
  return max;
}
function heatLevel(v, max) {
  if (!(v > 0) || !(max > 0)) return 0;
  return 1 + Math.min(5, Math.floor(v / max * 6));
}
function heatTables(k) {
  var inp = IN[k], scores = scoresOf(k), sc = scores[S.model], lines = inp.lines || [];
  var wrap = el('div', {id: 'heat'});
  var max = heatMax(scores, lines);
  var byFile = {}, order = [inp.file];
  lines.forEach(function (l, i) {
    if (!byFile[l[0]]) { byFile[l[0]] = {}; if (order.indexOf(l[0]) < 0) order.push(l[0]); }
    byFile[l[0]][l[1]] = i;
  });
  var marks = {};
  function mark(file, line, item) { var key = file + ':' + line; (marks[key] = marks[key] || []).push(item); }
  relevantFindings(inp).forEach(function (f) { mark(f.file, f.line, {finding: f}); });
  (inp.hazards || []).forEach(function (h) { mark(h.file, h.line, {hazard: h}); });
  Object.keys(marks).forEach(function (key) {
    var f = +key.split(':')[0];
    if (order.indexOf(f) < 0) order.push(f);
  });
  var peakFile = null;
  if (sc && sc.registers.peak_line) {
    order.forEach(function (f) { if (peakFile === null && byFile[f] && byFile[f][sc.registers.peak_line] !== undefined) peakFile = f; });
    if (peakFile === null) peakFile = inp.file;
  }
  append(wrap, el('p', {class: 'note'}, 'Per-line cycles on ' + (sc ? M[S.model].id : '?') +
    ': the model\u2019s ALU and TEX cycles for all emitted code shared among the lines in proportion to their ALU ops and ' +
    'texture fetches (see \u201cHow to read\u201d). Colour: ' + (S.scale === 'shared' ? 'the hottest line on any model' :
    'the hottest line on this model') + ' is darkest. Hover or focus a line (arrow keys move) for its figures.'));
  order.forEach(function (f) {
    var recs = byFile[f] || {};
    var src = F[f] && F[f].source;
    var lineNos = [];
    var showAll = src && f === inp.file && !S.onlyCost;
    if (showAll) { for (var n = 1; n <= src.length; n++) lineNos.push(n); }
    else {
      Object.keys(recs).forEach(function (n) { lineNos.push(+n); });
      Object.keys(marks).forEach(function (key) { var p = key.split(':'); if (+p[0] === f && lineNos.indexOf(+p[1]) < 0) lineNos.push(+p[1]); });
      lineNos.sort(function (a, b) { return a - b; });
    }
    if (recs[0] !== undefined && lineNos.indexOf(0) < 0) lineNos.push(0);
    if (!lineNos.length) return;
    var note = F[f] && F[f].note ? ' (' + F[f].note + ')' : '';
    var table = el('table', {class: 'src', 'data-file': f, 'aria-label': 'source of ' + fileOf(f) + ' with per-line cycles'},
      el('caption', null, fileOf(f) + (f === inp.file ? '' : ' (included)') + note),
      el('thead', null, el('tr', null, el('th', {scope: 'col'}, el('span', {class: 'sr'}, 'markers')), el('th', {scope: 'col'}, 'line'),
        el('th', {scope: 'col'}, 'ALU'), el('th', {scope: 'col'}, 'TEX'), el('th', {scope: 'col'}, el('span', {class: 'sr'}, 'heat bar')),
        el('th', {scope: 'col', style: 'text-align:left'}, 'source'))));
    var body = el('tbody');
    lineNos.forEach(function (n) {
      var i = recs[n];
      var has = i !== undefined && sc;
      var a = has ? sc.heat.alu[i] : 0, t = has ? sc.heat.tex[i] : 0;
      var items = marks[f + ':' + n] || [];
      var isPeak = sc && peakFile === f && n === sc.registers.peak_line;
      var gut = el('td', {class: 'gut'});
      items.forEach(function (it) {
        if (it.finding) {
          var on = it.finding.models.indexOf(M[S.model].id) >= 0 || !it.finding.models.length;
          gut.appendChild(el('span', {class: 'mk ' + it.finding.severity + (on ? '' : ' off'),
            title: it.finding.severity + ': ' + it.finding.message}, it.finding.severity.charAt(0).toUpperCase()));
        } else {
          gut.appendChild(el('span', {class: 'mk hz' + (hazardOn(it.hazard) ? '' : ' off'),
            title: 'FP16 hazard: ' + hazardText(it.hazard)}, '16'));
        }
      });
      if (isPeak) gut.appendChild(el('span', {class: 'mk reg', title: 'register peak on this model'}, 'R'));
      var w = max > 0 ? 86 / max : 0;
      var tr = el('tr', {class: 'line h' + heatLevel(a + t, max), tabindex: '-1', 'data-file': f, 'data-line': n,
          'data-rec': i === undefined ? -1 : i, 'data-alu': has ? a : '', 'data-tex': has ? t : ''},
        gut, el('td', {class: 'ln'}, n ? n : '\u2013'),
        el('td', {class: 'cy'}, has && a > 0 ? fmtSmart(a) : ''), el('td', {class: 'cy'}, has && t > 0 ? fmtSmart(t) : ''),
        el('td', {class: 'bar', 'aria-hidden': 'true'},
          a > 0 ? el('span', {class: 'hb a', style: 'width:' + (a * w).toFixed(1) + 'px'}) : null,
          t > 0 ? el('span', {class: 'hb t', style: 'width:' + (t * w).toFixed(1) + 'px'}) : null),
        el('td', {class: 'code'}, n === 0 ? '(code without a source line)' : src && src[n - 1] !== undefined ? src[n - 1] : ''));
      body.appendChild(tr);
      if (items.length) body.appendChild(annotationRow(items));
    });
    if (f === order[0] && sc) {
      var un = sc.heat.unattributed, T = sc.total;
      body.appendChild(el('tr', {class: 'foot'}, el('td', {colspan: 6},
        'Sum over the lines (every file) = all emitted code on ' + M[S.model].id + ': ALU ' + fmt(T.alu, 2) + ', TEX ' +
        fmt(T.tex, 2) + ' cycles' + (un.alu || un.tex ? ' (of which not on any line: ALU ' + fmt(un.alu, 2) + ', TEX ' + fmt(un.tex, 2) + ')' : '') +
        '; varyings ' + fmt(T.varying, 2) + ' cycles are not per line.')));
    }
    table.appendChild(body);
    wrap.appendChild(el('div', {class: 'scroll'}, table));
  });
  var rows = wrap.querySelectorAll('tr.line');
  if (rows.length) rows[0].setAttribute('tabindex', '0');
  wrap.addEventListener('keydown', onHeatKey);
  wrap.addEventListener('focusin', function (e) { var tr = e.target.closest && e.target.closest('tr.line'); if (tr) showTip(tr, k); });
  wrap.addEventListener('focusout', hideTip);
  wrap.addEventListener('mouseover', function (e) { var tr = e.target.closest && e.target.closest('tr.line'); if (tr) showTip(tr, k); });
  wrap.addEventListener('mouseleave', hideTip);
  return wrap;
}
var HAZARD_TEXT = {
  'constant-underflow': 'a constant below the smallest normal FP16 value (6.1e-5): subnormal, or 0 where subnormals flush',
  'constant-overflow': 'a constant beyond 65504: infinite at FP16',
  'divisor-underflow': 'a divisor (or rsq / log operand) that can be 0 at FP16',
  'overflow': 'a value that can exceed 65504 at FP16 and become infinite',
  'cancellation': 'c + x with x close to \u2212c: the FP16 rounding error of x becomes the result'
};
function hazardOn(h) { return !h.models || !h.models.length || h.models.indexOf(M[S.model].id) >= 0; }
function hazardText(h) {
  var s = h.message || HAZARD_TEXT[h.kind] || h.kind || 'hazard';
  if (h.op) s += ' (' + h.op + ')';
  if (Array.isArray(h.range)) {
    // JSON has no infinities: a missing bound is unbounded.
    s += '; at FP16 the value is in [' + (h.range[0] === null ? '\u2212inf' : h.range[0]) + ', ' +
         (h.range[1] === null ? '+inf' : h.range[1]) + ']';
  } else if (h.range) {
    s += '; range ' + h.range;
  }
  if (h.occurrences > 1) s += ' (' + h.occurrences + ' instances)';
  return s;
}
function annotationRow(items) {
  var td = el('td', {colspan: 6});
  items.forEach(function (it) {
    if (it.finding) {
      var f = it.finding, on = f.models.indexOf(M[S.model].id) >= 0 || !f.models.length;
      td.appendChild(el('div', {class: 'msg' + (on ? '' : ' off')},
        el('b', null, f.severity + ': '), f.message, ' [' + f.rule + ']',
        on ? '' : ' (not on ' + M[S.model].id + ')'));
      if (f.notes && f.notes.length) td.appendChild(el('ul', null, f.notes.map(function (n) { return el('li', null, n); })));
    } else {
      var hon = hazardOn(it.hazard);
      td.appendChild(el('div', {class: 'msg' + (hon ? '' : ' off')}, el('b', null, 'FP16 ' + (it.hazard.kind || 'hazard') + ': '),
        hazardText(it.hazard), hon ? '' : ' (not at FP16 on ' + M[S.model].id + ')'));
    }
  });
  return el('tr', {class: 'ann'}, td);
}
function onHeatKey(e) {
  var tr = e.target.closest && e.target.closest('tr.line');
  if (!tr) return;
  if (e.key === 'Escape') { hideTip(); return; }
  var rows = Array.prototype.slice.call($('heat').querySelectorAll('tr.line'));
  var i = rows.indexOf(tr), j = i;
  if (e.key === 'ArrowDown') j = i + 1; else if (e.key === 'ArrowUp') j = i - 1;
  else if (e.key === 'PageDown') j = i + 20; else if (e.key === 'PageUp') j = i - 20;
  else if (e.key === 'Home') j = 0; else if (e.key === 'End') j = rows.length - 1;
  else return;
  e.preventDefault();
  j = Math.max(0, Math.min(rows.length - 1, j));
  rows[i].setAttribute('tabindex', '-1');
  rows[j].setAttribute('tabindex', '0');
  rows[j].focus();
}
function showTip(tr, k) {
  var inp = IN[k], scores = scoresOf(k), sc = scores && scores[S.model], tip = $('tip');
  var f = +tr.getAttribute('data-file'), n = +tr.getAttribute('data-line'), i = +tr.getAttribute('data-rec');
  tip.textContent = '';
  append(tip, el('div', null, el('b', null, fileOf(f) + ':' + (n || '\u2013'))));
  if (i >= 0) {
    var l = inp.lines[i];
    append(tip, el('div', null, 'ALU ops: ' + l[2] + ' simple' + (l[5] ? ' (' + l[5] + ' at FP16)' : '') + ', ' + l[3] +
      ' complex, ' + l[4] + ' vector instructions'));
    append(tip, el('div', null, 'Texture fetches: ' + l[6]));
    if (sc) append(tip, el('div', null, 'On ' + M[S.model].id + ': ALU ' + fmt(sc.heat.alu[i], 3) + ' cycles, TEX ' +
      fmt(sc.heat.tex[i], 3) + ' cycles (shader: ALU ' + fmt(sc.total.alu, 2) + ', TEX ' + fmt(sc.total.tex, 2) + ')'));
  } else {
    append(tip, el('div', null, 'No operations counted on this line.'));
  }
  if (sc) {
    var r = sc.registers;
    append(tip, el('div', null, 'Registers on ' + M[S.model].id + ': peak ' + fmt(r.peak, 0) + ' ' + r.unit +
      (tr.querySelector('.mk.reg') ? ' here' : ' at line ' + r.peak_line) + ' (full occupancy up to ' + fmt(r.full_occupancy, 0) +
      ', file ' + fmt(r.file, 0) + ')'));
  }
  tr.querySelectorAll('.mk').forEach(function (mk) { if (mk.title) append(tip, el('div', null, mk.title)); });
  tip.hidden = false;
  var rect = tr.getBoundingClientRect();
  var top = rect.bottom + 4;
  if (top + tip.offsetHeight > window.innerHeight) top = Math.max(0, rect.top - tip.offsetHeight - 4);
  tip.style.top = top + 'px';
  tip.style.left = Math.max(4, Math.min(window.innerWidth - tip.offsetWidth - 8, rect.left + 160)) + 'px';
  tr.setAttribute('aria-describedby', 'tip');
}
function hideTip() {
  var tip = $('tip');
  tip.hidden = true;
  document.querySelectorAll('tr[aria-describedby]').forEach(function (t) { t.removeAttribute('aria-describedby'); });
}

// ---- plots ---------------------------------------------------------------
function niceStep(max, n) {
  var raw = max / (n || 5), p = Math.pow(10, Math.floor(Math.log(raw) / Math.LN10)), r = raw / p;
  return (r <= 1 ? 1 : r <= 2 ? 2 : r <= 5 ? 5 : 10) * p;
}
function axis(svg, x0, x1, y0, y1, max, caption) {
  if (!(max > 0)) return;
  var step = niceStep(max, 5);
  for (var v = 0; v <= max + 1e-9; v += step) {
    var x = x0 + (x1 - x0) * v / max;
    svg.appendChild(sv('line', {class: 'grid', x1: x, x2: x, y1: y0, y2: y1}));
    svg.appendChild(sv('text', {x: x, y: y1 + 12, 'text-anchor': 'middle'}, fmtSmart(v).replace(/\.0+$/, '')));
  }
  svg.appendChild(sv('line', {class: 'axis', x1: x0, x2: x0, y1: y0, y2: y1}));
  if (caption) svg.appendChild(sv('text', {x: x1, y: y1 + 24, 'text-anchor': 'end'}, caption));
}
function numbersTable(headers, rows) {
  return el('details', null, el('summary', null, 'Numbers'),
    el('table', null, el('thead', null, el('tr', null, headers.map(function (h) { return el('th', {scope: 'col'}, h); }))),
      el('tbody', null, rows.map(function (r) {
        return el('tr', null, r.map(function (c, i) { return i ? el('td', null, c) : el('th', {scope: 'row'}, c); }));
      }))));
}
function stackedBars(k) {
  var scores = scoresOf(k), models = visibleModels().filter(function (m) { return scores[m]; });
  var rowH = 17, left = 96, plotW = 420, top = 8, right = 124;
  var H = top + models.length * rowH + 30, W = left + plotW + right;
  var segs = [['alu_simple', 'ALU simple', 'var(--simple)'], ['alu_complex', 'ALU complex', 'var(--complex)'],
              ['tex', 'TEX', 'var(--tex)'], ['varying', 'varyings', 'var(--vary)']];
  var max = 0;
  models.forEach(function (m) {
    var L = scores[m].longest;
    max = Math.max(max, L.alu_simple + L.alu_complex + L.tex + L.varying, L.total);
  });
  max = max > 0 ? max * 1.05 : 1;
  var svg = sv('svg', {width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img', id: 'plot-stacked',
    'aria-label': 'Longest-path cycles per pipe for ' + label(k) + ' on ' + models.length + ' GPU models; the numbers are in the table below'});
  axis(svg, left, left + plotW, top, top + models.length * rowH, max, 'cycles (longest path)');
  var rows = [];
  models.forEach(function (m, r) {
    var L = scores[m].longest, b = scores[m].budget, y = top + r * rowH, x = left;
    svg.appendChild(sv('text', {x: left - 4, y: y + 12, 'text-anchor': 'end'}, M[m].id));
    segs.forEach(function (sg) {
      var v = L[sg[0]], w = plotW * v / max;
      if (w > 0) svg.appendChild(sv('rect', {x: x, y: y + 3, width: w, height: rowH - 6, fill: sg[2]},
        sv('title', null, M[m].id + ' ' + sg[1] + ': ' + fmt(v, 2) + ' cycles')));
      x += w;
    });
    var xe = left + plotW * L.total / max;
    svg.appendChild(sv('line', {x1: xe, x2: xe, y1: y + 1, y2: y + rowH - 1, stroke: '#111', 'stroke-width': 2},
      sv('title', null, M[m].id + ' estimate: ' + fmt(L.total, 2) + ' cycles (' + BOUND[L.bound] + '-bound)')));
    if (b && b.available <= max) {
      var xa = left + plotW * b.available / max;
      svg.appendChild(sv('line', {x1: xa, x2: xa, y1: y, y2: y + rowH, stroke: '#c0392b', 'stroke-width': 1.5, 'stroke-dasharray': '3 2'},
        sv('title', null, M[m].id + ' budget: ' + fmt(b.available, 1) + ' cycles available')));
    }
    svg.appendChild(sv('text', {x: left + plotW + 4, y: y + 12}, fmt(L.total, 1) + ' ' + (LETTER[L.bound] || '') +
      (b && b.available > max ? ' \u00b7 budget ' + fmt(b.available, 0) + ' \u2192' : '')));
    rows.push([M[m].id, fmt(L.alu_simple, 2), fmt(L.alu_complex, 2), fmt(L.tex, 2), fmt(L.varying, 2), fmt(L.total, 2),
               BOUND[L.bound], b ? fmt(b.available, 1) : '\u2013']);
  });
  var legend = el('div', {class: 'swatches', 'aria-hidden': 'true'}, segs.map(function (sg) {
    return el('span', null, el('span', {class: 'swatch', style: 'background:' + sg[2]}), sg[1]);
  }), el('span', null, el('span', {class: 'swatch', style: 'background:#111;width:3px'}), 'estimate (pipes overlap)'),
      el('span', null, el('span', {class: 'swatch', style: 'border:1px dashed #c0392b;width:3px'}), 'tier budget'));
  return el('figure', null, el('figcaption', null, 'Cycles per pipe, longest path'), legend, svg,
    el('p', {class: 'note', style: 'max-width:' + W + 'px'}, 'Each segment is one pipe\u2019s work. The pipes run in parallel ' +
      '(and on some GPUs complex ops have their own slot), so the estimate is below the sum of the segments.'),
    numbersTable(['model', 'ALU simple', 'ALU complex', 'TEX', 'varyings', 'estimate', 'bound', 'budget'], rows));
}
function ratioChart(k) {
  var scores = scoresOf(k), models = visibleModels().filter(function (m) { return scores[m]; });
  var rowH = 17, left = 96, plotW = 300, top = 8, right = 150;
  var H = top + models.length * rowH + 30, W = left + plotW + right;
  var max = 0;
  models.forEach(function (m) { max = Math.max(max, scores[m].alu_tex_ratio, scores[m].balance_point); });
  max = max > 0 ? max * 1.08 : 1;
  var svg = sv('svg', {width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img', id: 'plot-ratio',
    'aria-label': 'ALU:TEX ratio of ' + label(k) + ' against each model\u2019s balance point; the numbers are in the table below'});
  axis(svg, left, left + plotW, top, top + models.length * rowH, max, 'simple ALU ops per bilinear fetch');
  var rows = [];
  models.forEach(function (m, r) {
    var s = scores[m], y = top + r * rowH;
    var heavy = s.alu_tex_ratio > s.balance_point;
    svg.appendChild(sv('text', {x: left - 4, y: y + 12, 'text-anchor': 'end'}, M[m].id));
    if (s.alu_tex_ratio > 0)
      svg.appendChild(sv('rect', {x: left, y: y + 4, width: plotW * s.alu_tex_ratio / max, height: rowH - 8,
        fill: heavy ? 'var(--simple)' : 'var(--tex)'}, sv('title', null, M[m].id + ' ALU:TEX ' + fmt(s.alu_tex_ratio, 2))));
    var xb = left + plotW * s.balance_point / max, yc = y + rowH / 2;
    svg.appendChild(sv('path', {d: 'M' + xb + ' ' + (yc - 6) + 'L' + (xb + 5) + ' ' + yc + 'L' + xb + ' ' + (yc + 6) + 'L' + (xb - 5) + ' ' + yc + 'Z',
      fill: '#fff', stroke: '#111', 'stroke-width': 1.5}, sv('title', null, M[m].id + ' balance point ' + fmt(s.balance_point, 2))));
    svg.appendChild(sv('text', {x: left + plotW + 8, y: y + 12}, s.alu_tex_ratio > 0 ? fmt(s.alu_tex_ratio, 1) + ' vs ' +
      fmt(s.balance_point, 1) + (heavy ? ' ALU-heavy' : ' TEX-heavy') : 'no fetches'));
    rows.push([M[m].id, fmt(s.alu_tex_ratio, 2), fmt(s.balance_point, 2), s.alu_tex_ratio > 0 ? (heavy ? 'ALU' : 'TEX') : '\u2013']);
  });
  var legend = el('div', {class: 'swatches', 'aria-hidden': 'true'},
    el('span', null, el('span', {class: 'swatch', style: 'background:var(--simple)'}), 'ratio above the balance point (ALU-heavy)'),
    el('span', null, el('span', {class: 'swatch', style: 'background:var(--tex)'}), 'below it (TEX-heavy)'),
    el('span', null, '\u25c7 balance point'));
  return el('figure', null, el('figcaption', null, 'ALU:TEX against each model\u2019s balance point'), legend, svg,
    numbersTable(['model', 'ALU:TEX', 'balance point', 'heavier'], rows));
}
function keywordTable(file) {
  var entry = null;
  D.keyword_deltas.forEach(function (e) { if (e.file === file) entry = e; });
  var box = el('div', {id: 'keywords'});
  if (!entry) return box;
  var vis = visibleModels();
  append(box, [el('h3', null, 'Variant keywords: what each costs'),
    el('p', {class: 'note'}, 'Cycles on the longest path added by each keyword, per model. \u201cpaired\u201d: the mean over ' +
      'the variants with the keyword of (its cost \u2212 the cost of the same variant without it), i.e. averaged over the ' +
      'other axes; \u201cmeans\u201d (an axis without \u201c_\u201d): the mean of the variants with it minus the mean of the others ' +
      'on its axis. Red costs more, blue saves.')]);
  var table = el('table', {class: 'kw'},
    el('thead', null, el('tr', null, el('th', {scope: 'col'}, 'keyword'), el('th', {scope: 'col'}, 'method'),
      vis.map(function (m) { return el('th', {scope: 'col'}, M[m].id); }))));
  var body = el('tbody');
  entry.keywords.forEach(function (kw) {
    body.appendChild(el('tr', null, el('th', {scope: 'row'}, kw.keyword),
      el('td', null, kw.method + (kw.method === 'paired' ? ' (' + kw.pairs + ')' : ' (' + kw.with + ' vs ' + kw.without + ')')),
      vis.map(function (m) {
        var d = kw.delta[m], p = kw.percent[m];
        if (d === null || d === undefined) return el('td', {class: 'd'}, '\u2013');
        var a = Math.abs(p === null ? 0 : p);
        var cls = d === 0 ? '' : (d > 0 ? 'p' : 'n') + (a >= 25 ? 3 : a >= 10 ? 2 : 1);
        return el('td', {class: 'd ' + cls, title: kw.keyword + ' on ' + M[m].id + ': ' + (d > 0 ? '+' : '') + fmt(d, 2) + ' cycles'},
          (d > 0 ? '+' : '') + fmt(d, 1) + (p === null ? '' : ' (' + (p > 0 ? '+' : '') + fmt(p, 0) + '%)'));
      })));
  });
  table.appendChild(body);
  box.appendChild(el('div', {class: 'scroll'}, table));
  return box;
}
function renderBaseline() {
  var sec = $('baseline');
  sec.textContent = '';
  sec.setAttribute('aria-labelledby', 'baseline-h');
  sec.appendChild(el('h2', {id: 'baseline-h'}, '% of baseline'));
  if (!D.baseline) {
    sec.appendChild(el('p', {class: 'note'}, 'This report has no baseline. Run with --baseline FILE (e.g. the seed\u2019s ' +
      'baseline_normalized_blinn_phong.frag) to get the seed\u2019s \u201c% of baseline\u201d table as a chart here.'));
    return;
  }
  var vis = visibleModels(), ks = [];
  IN.forEach(function (inp, k) { if (scoresOf(k)) ks.push(k); });
  var rowH = 18, left = 330, plotW = 460, top = 8, right = 20;
  var H = top + ks.length * rowH + 30, W = left + plotW + right;
  var max = 100;
  ks.forEach(function (k) { vis.forEach(function (m) { var s = scoresOf(k)[m]; if (s && s.percent_of_baseline !== null) max = Math.max(max, s.percent_of_baseline); }); });
  max *= 1.05;
  var svg = sv('svg', {width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img', id: 'plot-baseline',
    'aria-label': 'Cost of every variant as a percentage of the baseline ' + D.baseline + ' on each GPU model; the numbers are in the table below'});
  axis(svg, left, left + plotW, top, top + ks.length * rowH, max, '% of the baseline\u2019s cycles on the same model');
  var x100 = left + plotW * 100 / max;
  svg.appendChild(sv('line', {x1: x100, x2: x100, y1: top, y2: top + ks.length * rowH, stroke: '#111', 'stroke-dasharray': '4 3'}));
  var shapes = {low: 'circle', mid: 'square', high: 'triangle'}, colors = {low: '#7b3294', mid: '#1b7837', high: '#2166ac'};
  var rows = [];
  ks.forEach(function (k, r) {
    var y = top + r * rowH + rowH / 2, sc = scoresOf(k);
    svg.appendChild(sv('text', {x: left - 6, y: y + 4, 'text-anchor': 'end'}, label(k).replace(/^.*\//, '')));
    var row = [label(k)];
    vis.forEach(function (m) {
      var s = sc[m];
      row.push(s && s.percent_of_baseline !== null ? fmt(s.percent_of_baseline, 0) + '% ' + (LETTER[s.longest.bound] || '') : '\u2013');
      if (!s || s.percent_of_baseline === null) return;
      var x = left + plotW * s.percent_of_baseline / max, t = M[m].tier, c = colors[t] || '#555';
      var big = m === S.model, rr = big ? 5 : 3.5;
      var title = sv('title', null, label(k) + ' on ' + M[m].id + ': ' + fmt(s.percent_of_baseline, 0) + '% of the baseline');
      var attrs = {fill: big ? c : 'none', stroke: c, 'stroke-width': big ? 2 : 1.2};
      var shape = shapes[t] || 'circle', node;
      if (shape === 'circle') node = sv('circle', Object.assign({cx: x, cy: y, r: rr}, attrs), title);
      else if (shape === 'square') node = sv('rect', Object.assign({x: x - rr, y: y - rr, width: 2 * rr, height: 2 * rr}, attrs), title);
      else node = sv('path', Object.assign({d: 'M' + x + ' ' + (y - rr - 1) + 'L' + (x + rr + 1) + ' ' + (y + rr) + 'L' + (x - rr - 1) + ' ' + (y + rr) + 'Z'}, attrs), title);
      svg.appendChild(node);
    });
    rows.push(row);
  });
  append(sec, [
    el('p', {class: 'note'}, 'The seed\u2019s table as a chart: each variant\u2019s longest-path cost as a percentage of ' + D.baseline +
      ' on the same GPU model (one mark per model; \u25cb low, \u25a1 mid, \u25b3 high tier; filled: the heat map\u2019s model, ' +
      M[S.model].id + '). The dashed line is 100%.'),
    el('figure', null, el('figcaption', null, '% of baseline per variant and model'), el('div', {class: 'scroll'}, svg),
      numbersTable(['variant'].concat(vis.map(function (m) { return M[m].id; })), rows))]);
}

// ---- findings ------------------------------------------------------------
function renderFindings() {
  var sec = $('findings');
  sec.textContent = '';
  sec.setAttribute('aria-labelledby', 'findings-h');
  sec.appendChild(el('h2', {id: 'findings-h'}, 'Findings'));
  if (!D.linted) {
    sec.appendChild(el('p', {class: 'note'}, 'This report was not linted (it comes from analyze or report); ' +
      'tierlint lint --format json gives the findings.'));
    return;
  }
  var rules = {};
  D.findings.forEach(function (f) { rules[f.rule] = (rules[f.rule] || 0) + 1; });
  append(sec, el('div', {class: 'controls'},
    selectEl('finding-severity', 'Severity:', [{value: 'all', text: 'all'}, {value: 'error', text: 'errors'},
      {value: 'warning', text: 'warnings and worse'}, {value: 'note', text: 'notes and worse'}], S.severity,
      function (v) { S.severity = v; keepFocus(renderFindingRows); }),
    selectEl('finding-rule', 'Rule:', [{value: 'all', text: 'all rules'}].concat(Object.keys(rules).sort().map(function (r) {
      return {value: r, text: r + ' (' + rules[r] + ')'};
    })), S.rule, function (v) { S.rule = v; keepFocus(renderFindingRows); })));
  sec.appendChild(el('div', {id: 'finding-rows'}));
  renderFindingRows();
}
function inputFor(f) {
  for (var k = 0; k < IN.length; k++) {
    var inp = IN[k];
    var inInput = inp.file === f.file || (f.inputs || []).indexOf(inp.file) >= 0;
    if (inInput && (!f.variants.length || f.variants.indexOf(inp.variant) >= 0)) return k;
  }
  return -1;
}
function renderFindingRows() {
  var box = $('finding-rows');
  box.textContent = '';
  var shown = D.findings.filter(function (f) {
    if (S.rule !== 'all' && f.rule !== S.rule) return false;
    if (S.severity === 'all') return true;
    return (SEV_RANK[f.severity] || 0) >= SEV_RANK[S.severity];
  });
  box.appendChild(el('p', {class: 'note', 'aria-live': 'polite'}, shown.length + ' of ' + plural(D.findings.length, 'finding')));
  var body = el('tbody');
  shown.forEach(function (f) {
    var k = inputFor(f);
    var where = fileOf(f.file) + ':' + f.line + (f.column ? ':' + f.column : '');
    body.appendChild(el('tr', {'data-fingerprint': f.fingerprint},
      el('td', {class: 'sev'}, el('span', {class: 'mk ' + f.severity, 'aria-hidden': 'true'}, f.severity.charAt(0).toUpperCase()), ' ', f.severity),
      el('td', null, f.rule),
      el('td', null, k >= 0 ? el('button', {class: 'link', type: 'button', onclick: function () { selectInput(k, f); }}, where) : where),
      el('td', null, f.message, f.notes.length ? el('ul', null, f.notes.map(function (n) { return el('li', null, n); })) : null),
      el('td', {title: f.models.join(', ')}, f.models.length === M.length ? 'all ' + M.length : f.models.join(', ')),
      el('td', null, f.variants.map(function (v) { return v || '(no keyword)'; }).join(', '))));
  });
  box.appendChild(el('div', {class: 'scroll'}, el('table', {class: 'findings'},
    el('thead', null, el('tr', null, ['severity', 'rule', 'where', 'message and notes', 'GPU models', 'variants'].map(function (h) {
      return el('th', {scope: 'col'}, h);
    }))), body)));
}

// ---- legend --------------------------------------------------------------
function renderLegend() {
  var sec = $('legend');
  sec.setAttribute('aria-labelledby', 'legend-h');
  append(sec, [el('h2', {id: 'legend-h'}, 'How to read this report'),
    el('ul', null,
      el('li', null, 'Cycles are per fragment (per vertex for vertex shaders) on one core of the model, as tierlint\u2019s cost model ' +
        'estimates them from the shader\u2019s SPIR-V and the model\u2019s data. The estimate is the slowest pipe plus the part of ' +
        'the other pipes that does not overlap with it.'),
      el('li', null, 'The matrix and the bars use the longest path through the shader; the heat map uses all emitted code ' +
        '(every branch counted once: the JSON\u2019s gpus[].cycles.total), since each line is counted once.'),
      el('li', null, 'Tier budget: the cycles one fragment may take at the tier\u2019s target resolution, frame rate and overdraw ' +
        '(budget.frame_share = needed / available).'),
      el('li', null, 'Per-line cycles are derived, not measured: the report has per-line operation counts (profile.lines) that ' +
        'do not depend on the GPU, and per-model totals. For each model the total ALU cycles are shared among the lines in ' +
        'proportion to their simple ALU work (vector instructions on vec4 and wide-vector ALUs, scalar operations elsewhere) and their ' +
        'complex operations, and the total TEX cycles in proportion to their texture fetches, so the lines add up to the totals. ' +
        'FP16 issue rates, complex-op kinds and the cube / dependent / LOD cost of each fetch are averaged over the shader.'),
      el('li', null, 'Markers: E / W / N = a finding (error, warning, note; faded when it does not apply to the selected model), ' +
        '16 = an FP16 hazard, R = the line where the register peak of the selected model is.'),
      el('li', null, 'Generated from the JSON report alone by tierlint ' + (D.tool.version || '') + '; the source text was read from ' +
        'disk when the page was generated (a missing file shows its per-line figures without text).')),
    el('h3', null, 'GPU models'),
    el('div', {class: 'scroll'}, el('table', {class: 'findings'},
      el('thead', null, el('tr', null, ['id', 'name', 'vendor', 'architecture', 'tier', 'OpenGL ES', 'ALU', 'fragment precision'].map(function (h) {
        return el('th', {scope: 'col'}, h);
      }))),
      el('tbody', null, M.map(function (m) {
        return el('tr', null, [m.id, m.name, m.vendor, m.architecture, m.tier, m.gles, m.alu, m.fragment_precision].map(function (c) { return el('td', null, c); }));
      }))))]);
}

function selectInput(k, finding) {
  S.input = k;
  renderShaderControls();
  renderShaderBody();
  var target = null;
  if (finding) {
    if (finding.models.length && finding.models.indexOf(M[S.model].id) < 0) {
      M.forEach(function (m, i) { if (finding.models[0] === m.id) S.model = i; });
      renderShaderControls();
      renderShaderBody();
    }
    target = document.querySelector('#heat tr.line[data-file="' + finding.file + '"][data-line="' + finding.line + '"]');
  }
  if (target) {
    document.querySelectorAll('#heat tr.line[tabindex="0"]').forEach(function (t) { t.setAttribute('tabindex', '-1'); });
    target.setAttribute('tabindex', '0');
    target.scrollIntoView({block: 'center'});
    target.focus({preventScroll: true});
  } else {
    $('shader').scrollIntoView();
    $('shader-variant').focus({preventScroll: true});
  }
}

renderHeader();
renderOverview();
renderShader();
renderBaseline();
renderFindings();
renderLegend();
document.addEventListener('keydown', function (e) { if (e.key === 'Escape') hideTip(); });
document.documentElement.setAttribute('data-ready', 'true');
})();
