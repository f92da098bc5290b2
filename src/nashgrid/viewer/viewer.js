// nashgrid viewer: plays equilibrium paths and recorded episodes on the map that nashgrid
// drew into the page, and shows each state's Nash Q table beside it. Plain JavaScript, no
// framework, no network; the data is the JSON of viewer/view_data.h inside the page.
(function () {
  'use strict';
  var SVG = 'http://www.w3.org/2000/svg';

  function svgEl(tag, attrs) {
    var e = document.createElementNS(SVG, tag);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    return e;
  }
  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  }
  // "n/d" (exact, any size) to a number for display.
  function value(text) {
    var s = String(text), k = s.indexOf('/');
    return k < 0 ? Number(s) : Number(s.slice(0, k)) / Number(s.slice(k + 1));
  }
  function dec(x) {
    if (typeof x === 'string') x = value(x);
    if (x === null || isNaN(x)) return '?';
    var r = Number(x.toPrecision(6));
    return String(Math.abs(r) < 1e-12 ? 0 : r);
  }

  function Viewer(root) {
    var D = JSON.parse(root.querySelector('script.ng-data').textContent);
    var n = D.robots.length, M = D.map, S = D.states;
    var svg = root.querySelector('.ng-map svg');
    var gArrows = svg.querySelector('.ng-arrows'), gRobots = svg.querySelector('.ng-robots');
    var inspect = root.querySelector('.ng-inspect');
    var source = root.querySelector('.ng-source'), slider = root.querySelector('.ng-slider');
    var counter = root.querySelector('.ng-counter'), info = root.querySelector('.ng-stepinfo');
    var message = root.querySelector('.ng-message'), playButton = root.querySelector('.ng-play');
    var speed = root.querySelector('.ng-speed');
    var byPlacement = new Map();
    var numStates = S.term.length;
    for (var s = 0; s < numStates; ++s) byPlacement.set(S.pos.slice(s * n, s * n + n).join(','), s);
    var frames = [], current = 0, timer = null, chosenState = -1, robots = [];

    function positions(s) { return S.pos.slice(s * n, s * n + n); }
    function label(cells) { return cells.map(function (c) { return M.label[c]; }).join(','); }
    function point(cells, r) {
      var same = 0, index = 0;
      for (var q = 0; q < n; ++q) if (cells[q] === cells[r]) { if (q < r) ++index; ++same; }
      var x = M.x[cells[r]], y = M.y[cells[r]];
      if (same > 1) {
        var a = 2 * Math.PI * index / same - Math.PI / 2;
        x += Math.cos(a) * M.unit * 0.2; y += Math.sin(a) * M.unit * 0.2;
      }
      return [x, y];
    }
    function actionName(a) { return D.actions[a]; }

    // Frames: what the map shows at each step. frame.s is the embedded state (or -1 when
    // the page does not carry it), frame.pos the cells, frame.set / frame.o the joint action
    // played there and the outcome that happened (absent at the last frame).
    function framesFromSteps(start, steps) {
      var out = [], s = start, pos = positions(start);
      for (var k = 0; k < steps.length; ++k) {
        var set = D.sets[steps[k][0]], o = steps[k][1];
        out.push({ s: s, pos: pos, set: set, o: o });
        s = set.o[o][0]; pos = set.o[o][1];
      }
      out.push({ s: s, pos: pos });
      return out;
    }
    // The equilibrium path from s: the most probable joint action and outcome each step,
    // until the game ends, a state repeats, the page does not carry the state, or 64 steps.
    function pathFrom(start) {
      var steps = [], seen = new Set(), s = start;
      while (s >= 0 && D.play && D.play[s] && !seen.has(s) && steps.length < 64) {
        seen.add(s);
        var p = D.play[s];
        steps.push([p[0], p[1]]);
        s = D.sets[p[0]].o[p[1]][0];
      }
      return framesFromSteps(start, steps);
    }

    function drawRobots(cells) {
      for (var r = 0; r < n; ++r) {
        var p = point(cells, r), g = robots[r];
        g.setAttribute('transform', 'translate(' + p[0].toFixed(1) + ',' + p[1].toFixed(1) + ')');
        g.setAttribute('data-cell', M.label[cells[r]]);
      }
    }
    function drawStep(frame) {
      while (gArrows.firstChild) gArrows.removeChild(gArrows.firstChild);
      if (!frame.set) return;
      var set = frame.set, out = set.o[frame.o];
      for (var r = 0; r < n; ++r) {
        var a = point(frame.pos, r), t = set.t[r];
        if (t !== frame.pos[r]) {
          var bx = M.x[t], by = M.y[t], dx = bx - a[0], dy = by - a[1], len = Math.hypot(dx, dy);
          if (len > 8) { bx -= dx / len * 4; by -= dy / len * 4; }
          var a1 = a;
          if (len > 0 && n === 2) {  // robots swapping cells: each arrow a little aside
            var side = 4 * (2 * r - 1), ox = -dy / len * side, oy = dx / len * side;
            a1 = [a[0] + ox, a[1] + oy]; bx += ox; by += oy;
          }
          var missed = out[1][r] !== t;
          gArrows.appendChild(svgEl('line', {
            x1: a1[0], y1: a1[1], x2: bx, y2: by, stroke: D.robots[r].colour, 'stroke-width': 3,
            'marker-end': 'url(#ng-head)', 'stroke-dasharray': missed ? '4 3' : 'none', class: 'ng-arrow'
          }));
        }
        if (out[4] >> r & 1)
          gArrows.appendChild(svgEl('circle', {
            cx: a[0], cy: a[1], r: M.unit * 0.36, fill: 'none', stroke: '#d62728', 'stroke-width': 3,
            class: 'ng-bounce'
          }));
      }
      if (set.c) {
        var aimed = {};
        set.t.forEach(function (c) { aimed[c] = (aimed[c] || 0) + 1; });
        Object.keys(aimed).forEach(function (c) {
          if (aimed[c] < 2) return;
          var x = M.x[c], y = M.y[c], h = M.unit * 0.16;
          gArrows.appendChild(svgEl('polygon', {
            points: [x, y - h, x + h, y, x, y + h, x - h, y].join(' '), fill: '#ff9f1c', stroke: '#8a4b00',
            class: 'ng-contest'
          }));
        });
      }
    }

    function jointText(set) {
      return '(' + set.a.map(actionName).join(', ') + ')';
    }
    function describeStep(k) {
      var f = frames[k];
      info.textContent = '';
      var head = el('div');
      head.textContent = 'State ' + label(f.pos) + (f.s >= 0 && S.term[f.s] ? ' (the game is over)' : '');
      info.appendChild(head);
      if (!f.set) {
        if (k === frames.length - 1 && f.s >= 0 && !S.term[f.s] && frames.length > 1)
          info.appendChild(el('div', 'ng-note', seenBefore(k) ? 'The path repeats from here.' : 'End of the recording.'));
        return;
      }
      var out = f.set.o[f.o], notes = [];
      for (var r = 0; r < n; ++r) {
        if (out[4] >> r & 1) notes.push(D.robots[r].name + ' bounced back (collision)');
        if (out[5] >> r & 1) notes.push(D.robots[r].name + '\u2019s move failed');
      }
      if (f.set.c) notes.push('a contest: the scenario\u2019s outcome override decides');
      var line = el('div', '', 'Joint action ' + jointText(f.set) + '; rewards ' + out[3].map(dec).join(', ') +
        (notes.length ? '; ' + notes.join('; ') : ''));
      info.appendChild(line);
      if (f.set.o.length > 1) {
        info.appendChild(el('div', '', 'A random step: outcome ' + (f.o + 1) + ' of ' + f.set.o.length + ' happened'));
        var ul = el('ul', 'ng-outcomes');
        f.set.o.forEach(function (o, i) {
          ul.appendChild(el('li', i === f.o ? 'ng-drawn' : '',
            'p = ' + o[2] + ': to ' + label(o[1]) + ', rewards ' + o[3].map(dec).join(', ') + (i === f.o ? '  \u2190 drawn' : '')));
        });
        info.appendChild(ul);
      }
    }
    function seenBefore(k) {
      for (var i = 0; i < k; ++i) if (frames[i].s === frames[k].s) return true;
      return false;
    }

    // ---- the inspector: values, Nash Q table(s), stage equilibria, learned Q ----
    function tableFor(s, q, mark, captionText) {
      var legal = S.legal[s], na = legal.map(function (l) { return l.length; });
      var tables = [], col = 1;
      for (var p = 2; p < n; ++p) col *= na[p];
      // Rows robot 1 x columns robot 2 for two robots; for more, one table per robot-1
      // action with rows robot 2 and columns the joint actions of robots 3..n.
      var blocks = n === 2 ? 1 : na[0];
      for (var b = 0; b < blocks; ++b) {
        var t = el('table');
        var cap = el('caption', '', n === 2 ? captionText : captionText + ', ' + D.robots[0].name + ' plays ' +
          actionName(legal[0][b]));
        t.appendChild(cap);
        var rowsPlayer = n === 2 ? 0 : 1, colsCount = n === 2 ? na[1] : col;
        var head = el('tr');
        head.appendChild(el('th', '', n === 2 ? D.robots[0].name + ' \\ ' + D.robots[1].name : D.robots[1].name + ' \\ ' +
          D.robots.slice(2).map(function (r) { return r.name; }).join(', ')));
        for (var c = 0; c < colsCount; ++c) head.appendChild(el('th', '', colName(legal, c)));
        t.appendChild(head);
        for (var i = 0; i < na[rowsPlayer]; ++i) {
          var tr = el('tr');
          tr.appendChild(el('th', '', actionName(legal[rowsPlayer][i])));
          for (var c2 = 0; c2 < colsCount; ++c2) {
            var joint = n === 2 ? i * na[1] + c2 : (b * na[1] + i) * col + c2;
            var cells = [];
            for (var pp = 0; pp < n; ++pp) cells.push(dec(q[joint * n + pp]));
            var td = el('td', mark ? mark(joint) : '', cells.join(', '));
            if (typeof q[joint * n] === 'string') {
              var exact = [];
              for (var p3 = 0; p3 < n; ++p3) exact.push(q[joint * n + p3]);
              td.title = exact.join(', ');
            }
            td.setAttribute('data-joint', joint);
            tr.appendChild(td);
          }
          t.appendChild(tr);
        }
        tables.push(t);
      }
      return tables;
      function colName(legal, c) {
        if (n === 2) return actionName(legal[1][c]);
        var names = [];
        for (var p = n - 1; p >= 2; --p) { names.unshift(actionName(legal[p][c % na[p]])); c = Math.floor(c / na[p]); }
        return names.join('/');
      }
    }
    function pureJoint(s, strategies) {
      var legal = S.legal[s], joint = 0;
      for (var p = 0; p < n; ++p) {
        var k = strategies[p].indexOf(1);
        if (k < 0 || strategies[p].some(function (x, i) { return i !== k && x > 0; })) return -1;
        joint = joint * legal[p].length + k;
      }
      return joint;
    }
    function showInspect(frame) {
      inspect.textContent = '';
      var s = frame.s;
      inspect.appendChild(el('h3', '', 'State ' + label(frame.pos)));
      if (s < 0) {
        inspect.appendChild(el('p', 'ng-note', 'This page does not carry this state (see the note under the map).'));
        return;
      }
      if (S.term[s]) { inspect.appendChild(el('p', '', 'Terminal: the game is over here.')); return; }
      if (!D.equilibrium) { inspect.appendChild(el('p', 'ng-note', 'No equilibrium in this page (--equilibrium none).')); return; }
      var play = D.play[s];
      inspect.appendChild(el('p', '', 'Equilibrium play (' + D.equilibrium.rule + '): ' + play[2]));
      var tab = D.tables[String(s)];
      if (!tab) {
        inspect.appendChild(el('p', 'ng-note', 'The Nash Q table of this state is not in the page.'));
        return;
      }
      var values = el('p', '');
      values.appendChild(document.createTextNode('Values: '));
      tab.v.forEach(function (v, r) {
        var span = el('span', '', (r ? ', ' : '') + D.robots[r].name + ' ' + dec(v));
        span.style.color = D.robots[r].colour;
        span.title = v;
        values.appendChild(span);
      });
      values.appendChild(document.createTextNode(tab.ok ? ' (no one-shot deviation gains here)' : ' (NOT an equilibrium here)'));
      inspect.appendChild(values);
      var pure = {}, chosen = -1;
      tab.eq.forEach(function (e) { var j = pureJoint(s, e.s); if (j >= 0) { pure[j] = true; if (e.c) chosen = j; } });
      var played = frame.set ? frame.set.j : -1;
      var mark = function (j) {
        return (j === chosen ? 'ng-chosen' : pure[j] ? 'ng-pure' : '') + (j === played ? ' ng-played' : '');
      };
      tableFor(s, tab.q, mark, 'Nash Q table (exact; hover for the fractions)').forEach(function (t) {
        t.classList.add('ng-qtable');
        inspect.appendChild(t);
      });
      inspect.appendChild(el('div', 'ng-note', 'Green: a pure stage equilibrium; dark green: the one played; ' +
        'outlined: the joint action of this step.'));
      inspect.appendChild(el('h4', '', 'Stage equilibria (' + tab.eq.length + ')'));
      var ol = el('ol', 'ng-equilibria');
      tab.eq.forEach(function (e) {
        ol.appendChild(el('li', e.c ? 'ng-chosen' : '', e.t + '  payoffs ' + e.p.map(dec).join(', ') + (e.c ? '  \u2190 played' : '')));
      });
      inspect.appendChild(ol);
      if (tab.lq) {
        tableFor(s, tab.lq, function (j) { return j === played ? 'ng-played' : ''; }, 'Learned Q (' + D.learned + ')')
          .forEach(function (t) { t.classList.add('ng-learned'); inspect.appendChild(t); });
        inspect.appendChild(el('p', 'ng-distance', 'Distance to the exact table (largest |learned \u2212 exact|): ' + dec(tab.dist)));
      }
    }

    function show(k) {
      current = Math.max(0, Math.min(k, frames.length - 1));
      var f = frames[current];
      drawRobots(f.pos);
      drawStep(f);
      slider.value = current;
      counter.textContent = 'step ' + current + ' / ' + (frames.length - 1);
      describeStep(current);
      showInspect(f);
      root.setAttribute('data-step', current);
      root.setAttribute('data-state', label(f.pos));
    }
    function load(value) {
      stop();
      source.value = value;
      if (value === 'start') frames = pathFrom(startLocal);
      else if (value === 'chosen') frames = pathFrom(chosenState);
      else {
        var e = D.episodes[Number(value.slice(1))];
        frames = framesFromSteps(e.start, e.steps);
      }
      slider.max = frames.length - 1;
      show(0);
    }
    function stop() {
      if (timer) clearInterval(timer);
      timer = null;
      playButton.textContent = 'play';
    }
    function play() {
      if (timer) return stop();
      if (current >= frames.length - 1) show(0);
      playButton.textContent = 'pause';
      timer = setInterval(function () {
        if (current >= frames.length - 1) return stop();
        show(current + 1);
      }, 700 / Number(speed.value));
    }
    // Moves one robot to a cell: the placement becomes the state played from, if it exists.
    function place(robot, cell) {
      var cells = frames[current].pos.slice();
      cells[robot] = cell;
      var s = byPlacement.get(cells.join(','));
      if (s === undefined) {
        message.textContent = D.embedded.all ? 'No such state: ' + label(cells) + ' (an obstacle, or a cell taken)'
          : 'State ' + label(cells) + ' is not in this page (nashgrid view --state ' + label(cells) + ' adds it).';
        show(current);
        return false;
      }
      message.textContent = '';
      chosenState = s;
      chosenOption.disabled = false;
      chosenOption.textContent = 'Equilibrium path from ' + label(cells);
      load('chosen');
      return true;
    }

    // ---- set-up ----
    var startLocal = D.start;
    var static_ = svg.querySelector('.ng-static');
    if (static_) static_.parentNode.removeChild(static_);
    for (var r = 0; r < n; ++r) {
      var g = svgEl('g', { class: 'ng-robot', 'data-robot': r });
      g.appendChild(svgEl('circle', { r: M.unit * 0.3 * (n > 1 ? 0.85 : 1), fill: D.robots[r].colour, stroke: '#fff', 'stroke-width': 2 }));
      var t = svgEl('text', { 'text-anchor': 'middle', 'dominant-baseline': 'central', fill: '#fff', 'font-weight': 'bold', 'font-size': M.unit * 0.26 });
      t.textContent = String(r + 1);
      g.appendChild(t);
      var title = svgEl('title', {});
      title.textContent = D.robots[r].name;
      g.appendChild(title);
      gRobots.appendChild(g);
      robots.push(g);
    }
    var option = function (value, text) { var o = el('option', '', text); o.value = value; source.appendChild(o); return o; };
    if (D.play) option('start', 'Equilibrium path from the start');
    var chosenOption = option('chosen', 'Equilibrium path from a dragged placement');
    chosenOption.disabled = true;
    D.episodes.forEach(function (e, i) { option('e' + i, e.name); });

    // Dragging: the robot follows the pointer and lands on the nearest cell.
    var drag = null;
    function svgPoint(ev) {
      var m = svg.getScreenCTM().inverse(), p = svg.createSVGPoint();
      p.x = ev.clientX; p.y = ev.clientY;
      return p.matrixTransform(m);
    }
    robots.forEach(function (g, r) {
      g.addEventListener('pointerdown', function (ev) {
        stop();
        drag = r;
        g.setPointerCapture(ev.pointerId);
        ev.preventDefault();
      });
      g.addEventListener('pointermove', function (ev) {
        if (drag !== r) return;
        var p = svgPoint(ev);
        g.setAttribute('transform', 'translate(' + p.x.toFixed(1) + ',' + p.y.toFixed(1) + ')');
      });
      g.addEventListener('pointerup', function (ev) {
        if (drag !== r) return;
        drag = null;
        var p = svgPoint(ev), best = -1, bestD = Infinity;
        for (var c = 0; c < M.label.length; ++c) {
          if (M.blocked[c]) continue;
          var d = Math.hypot(M.x[c] - p.x, M.y[c] - p.y);
          if (d < bestD) { bestD = d; best = c; }
        }
        if (best >= 0 && bestD < M.unit) place(r, best); else show(current);
      });
    });
    root.querySelector('.ng-first').addEventListener('click', function () { stop(); show(0); });
    root.querySelector('.ng-prev').addEventListener('click', function () { stop(); show(current - 1); });
    root.querySelector('.ng-next').addEventListener('click', function () { stop(); show(current + 1); });
    root.querySelector('.ng-last').addEventListener('click', function () { stop(); show(frames.length - 1); });
    playButton.addEventListener('click', play);
    slider.addEventListener('input', function () { stop(); show(Number(slider.value)); });
    source.addEventListener('change', function () { load(source.value); });
    speed.addEventListener('change', function () { if (timer) { stop(); play(); } });

    if (D.play) load('start');
    else if (D.episodes.length) load('e0');
    else { frames = [{ s: startLocal, pos: positions(startLocal) }]; show(0); }
    // A page with one viewer opens where its address says: #state=5,6 (the equilibrium path
    // from there), #episode=K, and &step=N.
    if (document.querySelectorAll('.ng-viewer').length === 1 && location.hash.length > 1) {
      var want = new URLSearchParams(location.hash.slice(1));
      if (want.has('episode') && D.episodes[Number(want.get('episode'))]) load('e' + Number(want.get('episode')));
      if (want.has('state')) {
        var s0 = byPlacement.get(want.get('state').split(',').map(function (l) { return M.label.indexOf(l); }).join(','));
        if (s0 !== undefined) { chosenState = s0; chosenOption.disabled = false; load('chosen'); }
      }
      if (want.has('step')) show(Number(want.get('step')));
    }

    // For tests and scripting: what the page shows, and the same moves a user makes.
    root.ngViewer = {
      frames: function () { return frames.map(function (f) { return label(f.pos); }); },
      show: show, load: load, place: place,
      robotCells: function () { return robots.map(function (g) { return g.getAttribute('data-cell'); }); },
      current: function () { return current; }
    };
  }

  var t0 = performance.now();
  document.querySelectorAll('.ng-viewer').forEach(function (root) {
    try { Viewer(root); } catch (e) {
      var m = root.querySelector('.ng-message');
      if (m) m.textContent = 'viewer error: ' + e;
      root.setAttribute('data-error', String(e));
    }
  });
  document.documentElement.setAttribute('data-ng-ready', (performance.now() - t0).toFixed(1));
})();
