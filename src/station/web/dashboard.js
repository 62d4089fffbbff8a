// The station's live dashboard: polls /api/state, plots the last minute of the loops, the
// turbidity and the dead-reckoned track, and sends the operator's commands to /api/command. Plain ES2017; every field of the snapshot may be
// missing or null (before the vehicle's first message, or from an older station).
(function () {
  'use strict';

  var POLL_MS = 200;
  var FLAGS = ['link_lost', 'depth_fault', 'gyro_fault', 'ascending', 'params_defaulted', 'reset_watchdog', 'turbidity_rail'];
  var GAINS = ['HV_KP', 'HV_KI', 'YAW_KP', 'YAW_KI', 'HV_FF'];
  var THRUSTERS = ['vertical', 'left', 'right'];  // servo1..3
  var MAX_EVENTS = 12;
  var MAX_REPLIES = 4;

  var query = new URLSearchParams(window.location.search);
  var token = query.get('token');
  var selftest = {
    kind: query.get('selftest'),
    depth: parseFloat(query.get('depth')),
    phase: 'idle',  // idle -> sent -> awaiting -> done
  };

  var snapshots = 0;
  var charts = {};
  var last = null;  // the latest snapshot

  // ---- helpers ----

  function $(id) { return document.getElementById(id); }

  // The token goes on every request as a query parameter, as the page got it.
  function api(path) {
    return token === null ? path : path + '?token=' + encodeURIComponent(token);
  }

  function field(obj, path) {
    var v = obj;
    for (var i = 0; i < path.length; ++i) {
      if (v === null || typeof v !== 'object') return undefined;
      v = v[path[i]];
    }
    return v === null ? undefined : v;
  }

  function isNum(v) { return typeof v === 'number' && isFinite(v); }

  function fmt(v, digits, unit) {
    if (!isNum(v)) return '—';
    return v.toFixed(digits) + (unit ? ' ' + unit : '');
  }

  function count(v) { return isNum(v) ? String(Math.round(v)) : '—'; }

  function setText(id, text) {
    var el = $(id);
    if (el && el.textContent !== text) el.textContent = text;
  }

  function setPill(id, text, cls) {
    var el = $(id);
    if (!el) return;
    setText(id, text);
    el.className = 'pill ' + cls;
  }

  // ---- charts ----

  // A y range at least minSpan wide, so that sensor noise on a steady value does not fill the
  // plot with magnified wiggles.
  function spanAtLeast(minSpan) {
    return function (u, lo, hi) {
      if (!isNum(lo) || !isNum(hi)) return [-minSpan / 2, minSpan / 2];
      if (hi - lo < minSpan) {
        var mid = (lo + hi) / 2;
        lo = mid - minSpan / 2;
        hi = mid + minSpan / 2;
      }
      return uPlot.rangeNum(lo, hi, 0.1, true);
    };
  }

  // Turbidity is never negative: a range that would start below 0 starts at 0.
  function nonNegative(range) {
    return function (u, lo, hi) {
      var r = range(u, lo, hi);
      return r[0] < 0 ? [0, r[1] - r[0]] : r;
    };
  }

  function makeChart(id, series, yScale) {
    var el = $(id);
    var opts = {
      width: Math.max(200, el.clientWidth),
      height: Math.max(100, el.clientHeight - 24),
      legend: { live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false }, y: yScale || {} },
      axes: [
        { label: 't [s]', labelSize: 18, size: 30, stroke: '#555', grid: { stroke: '#eee' } },
        { size: 50, stroke: '#555', grid: { stroke: '#eee' } },
      ],
      series: [{ label: 't' }].concat(series),
    };
    var data = [[]];
    for (var i = 0; i < series.length; ++i) data.push([]);
    return new uPlot(opts, data, el);
  }

  function initCharts() {
    if (typeof uPlot === 'undefined') {
      setText('poll', 'uPlot missing: no charts');
      return;
    }
    charts.depth = {
      plot: makeChart('chart-depth', [
        { label: 'depth', stroke: '#1f6fd1', width: 2, value: function (u, v) { return fmt(v, 2, 'm'); } },
        { label: 'setpoint', stroke: '#e07b00', width: 1.5, dash: [6, 4], value: function (u, v) { return fmt(v, 2, 'm'); } },
      ], { dir: -1, range: spanAtLeast(0.2) }),  // depth grows downwards, like the water
      keys: ['depth_m', 'depth_sp_m'],
    };
    charts.yaw = {
      plot: makeChart('chart-yaw', [
        { label: 'heading', stroke: '#2a9d4b', width: 2, value: function (u, v) { return fmt(v, 3, 'rad'); } },
        { label: 'setpoint', stroke: '#e07b00', width: 1.5, dash: [6, 4], value: function (u, v) { return fmt(v, 3, 'rad'); } },
      ], { range: spanAtLeast(0.2) }),
      keys: ['yaw_rad', 'yaw_sp_rad'],
      wraps: true,  // unwrapHeading
    };
    charts.u = {
      plot: makeChart('chart-u', [
        { label: 'u_heave', stroke: '#7b3fc4', width: 1.5, value: function (u, v) { return fmt(v, 0); } },
        { label: 'u_yaw', stroke: '#c2185b', width: 1.5, value: function (u, v) { return fmt(v, 0); } },
      ], { range: spanAtLeast(50) }),
      keys: ['u_heave', 'u_yaw'],
    };
    charts.turb = {
      plot: makeChart('chart-turb', [
        { label: 'turbidity', stroke: '#8a5a00', fill: 'rgba(138, 90, 0, 0.08)', width: 2, value: function (u, v) { return fmt(v, 2, 'NTU'); } },
      ], { range: nonNegative(spanAtLeast(1)) }),
      keys: ['turbidity_ntu'],
    };
    window.addEventListener('resize', resizeCharts);
    resizeCharts();
  }

  // Each plot fills its box, less the legend uPlot puts under it.
  function resizeCharts() {
    Object.keys(charts).forEach(function (k) {
      var plot = charts[k].plot;
      var box = plot.root.parentNode;
      var legend = plot.root.querySelector('.u-legend');
      var h = box.clientHeight - (legend ? legend.offsetHeight : 0);
      plot.setSize({ width: Math.max(200, box.clientWidth), height: Math.max(100, h) });
    });
  }

  // Columns for uPlot from the snapshot's series: x strictly increasing, values numbers or null
  // (a gap), whatever the station sent.
  function columns(series, keys) {
    var t = field(series, ['t']);
    var cols = [[]];
    keys.forEach(function () { cols.push([]); });
    if (!Array.isArray(t)) return cols;
    var ys = keys.map(function (k) { var a = field(series, [k]); return Array.isArray(a) ? a : []; });
    var prev = -Infinity;
    for (var i = 0; i < t.length; ++i) {
      if (!isNum(t[i]) || t[i] <= prev) continue;
      prev = t[i];
      cols[0].push(t[i]);
      for (var j = 0; j < ys.length; ++j) cols[j + 1].push(isNum(ys[j][i]) ? ys[j][i] : null);
    }
    return cols;
  }

  // Headings live in [-pi, pi): one held near +-pi would jump across the whole chart with every
  // wiggle. The heading is drawn on the branch nearest its setpoint (sp + wrap(heading - sp)),
  // and where there is no setpoint the line breaks at a wrap.
  function unwrapHeading(cols) {
    var h = cols[1], sp = cols[2], prev = null;
    for (var i = 0; i < h.length; ++i) {
      if (h[i] === null) continue;
      if (sp[i] !== null) {
        var d = h[i] - sp[i];
        h[i] = sp[i] + (d - 2 * Math.PI * Math.round(d / (2 * Math.PI)));
      } else if (prev !== null && Math.abs(h[i] - prev) > Math.PI) {
        prev = h[i];
        h[i] = null;
        continue;
      }
      prev = h[i];
    }
  }

  // Returns the points drawn: depth (all of them) and turbidity (the non-null ones).
  function updateCharts(s) {
    var series = field(s, ['series']);
    var drawn = { depth: 0, turbidity: 0 };
    Object.keys(charts).forEach(function (k) {
      var c = charts[k];
      var cols = columns(series, c.keys);
      if (c.wraps) unwrapHeading(cols);
      c.plot.setData(cols);
      if (k === 'depth') drawn.depth = cols[0].length;
      if (k === 'turb') drawn.turbidity = cols[1].filter(isNum).length;
    });
    return drawn;
  }

  // ---- track: North against East on a canvas, one metre the same length both ways ----

  // viridis, as .ramp in the stylesheet
  var RAMP = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  var NO_READING = '#a8b0bd';

  function rampColor(f) {
    f = Math.max(0, Math.min(1, isNum(f) ? f : 0.5)) * (RAMP.length - 1);
    var i = Math.min(RAMP.length - 2, Math.floor(f)), w = f - i;
    var rgb = [0, 1, 2].map(function (c) { return Math.round(RAMP[i][c] + (RAMP[i + 1][c] - RAMP[i][c]) * w); });
    return 'rgb(' + rgb.join(',') + ')';
  }

  // 1, 2 or 5 times a power of ten, about span / n.
  function niceStep(span, n) {
    var raw = span / n, p = Math.pow(10, Math.floor(Math.log10(raw))), m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }

  // The window's positions (null where the series has none), and the turbidity at each.
  function trackPoints(series) {
    var n = field(series, ['north_m']), e = field(series, ['east_m']), q = field(series, ['turbidity_ntu']);
    var pts = [];
    if (!Array.isArray(n) || !Array.isArray(e)) return pts;
    for (var i = 0; i < Math.min(n.length, e.length); ++i) {
      pts.push(isNum(n[i]) && isNum(e[i]) ? { n: n[i], e: e[i], q: Array.isArray(q) && isNum(q[i]) ? q[i] : null } : null);
    }
    return pts;
  }

  // Draws the track of the snapshot; returns the number of points drawn.
  function drawTrack(s) {
    var canvas = $('track-plot'), box = $('track-box');
    if (!canvas || !canvas.getContext) return 0;
    var pts = trackPoints(field(s, ['series']));
    var valid = pts.filter(function (p) { return p !== null; });
    var v = field(s, ['vehicle']);
    var cur = isNum(field(v, ['north_m'])) && isNum(field(v, ['east_m']))
      ? { n: v.north_m, e: v.east_m } : valid.length ? valid[valid.length - 1] : null;

    // Turbidity colour scale over the window, at least 0.2 NTU wide.
    var qs = valid.map(function (p) { return p.q; }).filter(isNum);
    var qLo = qs.length ? Math.min.apply(null, qs) : NaN, qHi = qs.length ? Math.max.apply(null, qs) : NaN;
    if (qHi - qLo < 0.2) { var qm = (qLo + qHi) / 2; qLo = qm - 0.1; qHi = qm + 0.1; }
    var qDigits = qHi - qLo < 2 ? 2 : 1;
    setText('track-lo', fmt(qLo, qDigits));
    setText('track-hi', fmt(qHi, qDigits));
    function color(p) { return p && isNum(p.q) ? rampColor((p.q - qLo) / (qHi - qLo)) : NO_READING; }

    var w = box.clientWidth, h = box.clientHeight, dpr = window.devicePixelRatio || 1;
    if (w < 40 || h < 40) return valid.length;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    var ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);

    // Extent of the points, at least 2 m each way, centred; the same scale on both axes.
    var e0 = Infinity, e1 = -Infinity, n0 = Infinity, n1 = -Infinity;
    valid.concat(cur ? [cur] : []).forEach(function (p) {
      e0 = Math.min(e0, p.e); e1 = Math.max(e1, p.e); n0 = Math.min(n0, p.n); n1 = Math.max(n1, p.n);
    });
    if (!isNum(e0)) { e0 = n0 = -1; e1 = n1 = 1; }
    var ml = 36, mr = 8, mt = 8, mb = 20;
    var pw = w - ml - mr, ph = h - mt - mb;
    var ce = (e0 + e1) / 2, cn = (n0 + n1) / 2;
    var pad = 14;  // px kept clear around the points, for the vehicle's marker
    var k = Math.min((pw - 2 * pad) / Math.max(e1 - e0, 2), (ph - 2 * pad) / Math.max(n1 - n0, 2));  // px per m
    function X(e) { return ml + pw / 2 + (e - ce) * k; }
    function Y(n) { return mt + ph / 2 - (n - cn) * k; }

    // Grid and ticks (the axes are named in the panel's title).
    var step = niceStep(Math.max(Math.min(pw, ph) / 4, 36) / k, 1);  // about 4 lines, labels apart
    var digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    function tick(m) { return (Math.abs(m) < step * 1e-6 ? 0 : m).toFixed(digits); }
    ctx.font = '11px system-ui, sans-serif';
    ctx.lineWidth = 1;
    ctx.fillStyle = '#555';
    var m;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (m = Math.ceil((ce - pw / 2 / k) / step) * step; X(m) <= ml + pw + 0.5; m += step) {
      ctx.strokeStyle = Math.abs(m) < step * 1e-6 ? '#c5ccd8' : '#eee';
      ctx.beginPath(); ctx.moveTo(Math.round(X(m)) + 0.5, mt); ctx.lineTo(Math.round(X(m)) + 0.5, mt + ph); ctx.stroke();
      ctx.fillText(tick(m), X(m), mt + ph + 4);
    }
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (m = Math.ceil((cn - ph / 2 / k) / step) * step; Y(m) >= mt - 0.5; m += step) {
      ctx.strokeStyle = Math.abs(m) < step * 1e-6 ? '#c5ccd8' : '#eee';
      ctx.beginPath(); ctx.moveTo(ml, Math.round(Y(m)) + 0.5); ctx.lineTo(ml + pw, Math.round(Y(m)) + 0.5); ctx.stroke();
      ctx.fillText(tick(m), ml - 4, Y(m));
    }
    ctx.strokeStyle = '#dde2ea';
    ctx.strokeRect(ml + 0.5, mt + 0.5, pw - 1, ph - 1);

    ctx.save();
    ctx.beginPath();
    ctx.rect(ml, mt, pw, ph);
    ctx.clip();
    // The path, each leg in the colour of the turbidity where it ends; a gap where a point is missing.
    ctx.lineWidth = 2;
    ctx.lineCap = 'round';
    for (var i = 1; i < pts.length; ++i) {
      if (!pts[i] || !pts[i - 1]) continue;
      ctx.strokeStyle = color(pts[i]);
      ctx.beginPath(); ctx.moveTo(X(pts[i - 1].e), Y(pts[i - 1].n)); ctx.lineTo(X(pts[i].e), Y(pts[i].n)); ctx.stroke();
    }
    valid.forEach(function (p) {
      ctx.fillStyle = color(p);
      ctx.beginPath(); ctx.arc(X(p.e), Y(p.n), 2, 0, 2 * Math.PI); ctx.fill();
    });
    // Where the window starts: an open circle.
    if (valid.length) {
      ctx.strokeStyle = '#1d2430';
      ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(X(valid[0].e), Y(valid[0].n), 4, 0, 2 * Math.PI); ctx.stroke();
    }
    // The vehicle: a triangle along its heading (yaw from North towards East), or a dot.
    if (cur) {
      var x = X(cur.e), y = Y(cur.n), yaw = field(v, ['yaw_rad']);
      ctx.fillStyle = color(valid.length ? valid[valid.length - 1] : null);
      ctx.strokeStyle = '#1d2430';
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      if (isNum(yaw)) {
        [0, 2.5, -2.5].forEach(function (a, j) {
          var r = j === 0 ? 11 : 7;
          var px = x + r * Math.sin(yaw + a), py = y - r * Math.cos(yaw + a);
          if (j === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
        });
        ctx.closePath();
      } else {
        ctx.arc(x, y, 5, 0, 2 * Math.PI);
      }
      ctx.fill();
      ctx.stroke();
    }
    ctx.restore();
    return valid.length;
  }

  // ---- panels ----

  function renderStatus(s) {
    var connected = field(s, ['connected']);
    if (connected === true) setPill('conn', 'vehicle connected', 'good');
    else if (connected === false) setPill('conn', 'vehicle not connected', 'bad');
    else setPill('conn', 'vehicle ?', 'unknown');

    var armed = field(s, ['armed']);
    if (armed === true) setPill('armed', 'ARMED', 'warn');
    else if (armed === false) setPill('armed', 'disarmed', 'neutral');
    else setPill('armed', 'armed ?', 'unknown');

    var mode = field(s, ['mode']);
    setPill('mode', typeof mode === 'string' ? mode.replace(/_/g, ' ') : 'mode ?', typeof mode === 'string' ? 'neutral' : 'unknown');
    setText('t', fmt(field(s, ['t']), 1));
    var transport = field(s, ['transport']);
    setText('transport', typeof transport === 'string' ? transport : '—');

    var sel = $('sel-mode');
    if (typeof mode === 'string' && document.activeElement !== sel && !sel.dataset.dirty) {
      for (var i = 0; i < sel.options.length; ++i) if (sel.options[i].value === mode) sel.value = mode;
    }
  }

  function renderVehicle(s) {
    var v = field(s, ['vehicle']);
    setText('v-depth', fmt(field(v, ['depth_m']), 2, 'm'));
    setText('v-depth-sp', fmt(field(v, ['depth_sp_m']), 2, 'm'));
    setText('v-yaw', fmt(field(v, ['yaw_rad']), 3, 'rad'));
    setText('v-yaw-sp', fmt(field(v, ['yaw_sp_rad']), 3, 'rad'));
    setText('v-yaw-rate', fmt(field(v, ['yaw_rate_rad_s']), 3, 'rad/s'));
    setText('v-speed', fmt(field(v, ['speed_m_s']), 2, 'm/s'));
    setText('v-north', fmt(field(v, ['north_m']), 2, 'm'));
    setText('v-east', fmt(field(v, ['east_m']), 2, 'm'));
    setText('v-u-heave', fmt(field(v, ['u_heave']), 0));
    setText('v-u-yaw', fmt(field(v, ['u_yaw']), 0));
    prefill($('in-depth'), field(v, ['depth_sp_m']));
    prefill($('in-yaw'), field(v, ['yaw_sp_rad']));

    var servo = field(v, ['servo']);
    var box = $('thrusters');
    THRUSTERS.forEach(function (name, i) {
      var row = box.children[i];
      if (!row) {
        row = document.createElement('div');
        row.className = 'thruster';
        var label = document.createElement('span');
        label.className = 'thruster-name';
        label.textContent = name;
        var track = document.createElement('span');
        track.className = 'track';
        var bar = document.createElement('span');
        bar.className = 'bar';
        track.appendChild(bar);
        var value = document.createElement('span');
        value.className = 'thruster-value';
        row.appendChild(label);
        row.appendChild(track);
        row.appendChild(value);
        box.appendChild(row);
      }
      var us = Array.isArray(servo) ? servo[i] : undefined;
      var bar2 = row.querySelector('.bar');
      row.querySelector('.thruster-value').textContent = count(us);
      if (isNum(us)) {
        // 1500 us is neutral; +-500 us is full thrust.
        var f = Math.max(-1, Math.min(1, (us - 1500) / 500));
        bar2.style.left = (50 + Math.min(0, f) * 50) + '%';
        bar2.style.width = (Math.abs(f) * 50) + '%';
        bar2.className = 'bar ' + (f >= 0 ? 'fwd' : 'rev');
      } else {
        bar2.style.width = '0';
      }
    });
  }

  // The latest reading, never a stale number while the sensor is at a rail.
  function renderTurbidity(s) {
    var v = field(s, ['vehicle']);
    var status = field(v, ['turbidity_status']), ntu = field(v, ['turbidity_ntu']);
    var rail = status === 'rail' || field(s, ['flags', 'turbidity_rail']) === true;
    var text, cls, title;
    if (rail) {
      text = '⚠ sensor at a rail — no reading'; cls = 'rail';
      title = 'the sensor output is stuck at a supply rail: the vehicle withholds the reading';
    } else if (status === 'ok' && isNum(ntu)) {
      text = fmt(ntu, 2, 'NTU'); cls = 'ok'; title = 'latest reading';
    } else if (status === 'ok' || status === 'none') {
      text = 'no reading'; cls = 'none'; title = 'no reading since the previous position report';
    } else {
      text = '—'; cls = 'unknown'; title = 'no turbidity status from the station';
    }
    setText('v-turb', text);
    var el = $('v-turb');
    el.className = 'readout ' + cls;
    el.title = title;
    $('turb-box').classList.toggle('alert', rail);
  }

  function renderLink(s) {
    var l = field(s, ['link']);
    setText('l-frames', count(field(l, ['frames'])));
    setText('l-sent', count(field(l, ['sent'])));
    setText('l-lost', count(field(l, ['lost'])));
    setText('l-crc', count(field(l, ['crc_errors'])));
    setText('l-dropped', count(field(l, ['bytes_dropped'])));
    setText('l-losses', count(field(l, ['link_losses'])));
    var mean = field(l, ['latency_ms', 'mean']), max = field(l, ['latency_ms', 'max']);
    var n = field(l, ['latency_ms', 'samples']);
    setText('l-latency', isNum(mean) ? fmt(mean, 1) + ' ms mean, ' + fmt(max, 1) + ' ms max (' + count(n) + ')' : '—');
    $('l-lost').className = isNum(field(l, ['lost'])) && field(l, ['lost']) > 0 ? 'alert' : '';
    $('l-crc').className = isNum(field(l, ['crc_errors'])) && field(l, ['crc_errors']) > 0 ? 'alert' : '';
  }

  function renderFlags(s) {
    var flags = field(s, ['flags']);
    var names = FLAGS.slice();
    if (flags && typeof flags === 'object') {
      Object.keys(flags).forEach(function (k) { if (names.indexOf(k) < 0) names.push(k); });
    }
    var box = $('flags');
    names.forEach(function (name, i) {
      var chip = box.children[i];
      if (!chip) {
        chip = document.createElement('span');
        box.appendChild(chip);
      }
      var v = field(flags, [name]);
      chip.textContent = name.replace(/_/g, ' ');
      chip.className = 'flag ' + (v === true ? 'on' : v === false ? 'off' : 'unknown');
      chip.title = name + ': ' + (v === true ? 'true' : v === false ? 'false' : 'unknown');
    });
    while (box.children.length > names.length) box.removeChild(box.lastChild);
  }

  function renderMission(s) {
    var m = field(s, ['mission']);
    var name = field(m, ['name']);
    setText('m-name', typeof name === 'string' && name ? name : 'no mission');
    var state = field(m, ['state']);
    var cls = { idle: 'neutral', stopped: 'neutral', running: 'warn', completed: 'good', failed: 'bad' }[state] || 'unknown';
    setPill('m-state', typeof state === 'string' ? state : '—', cls);
    var step = field(m, ['step']), steps = field(m, ['steps']);
    setText('m-step', 'step ' + count(step) + ' / ' + count(steps));
    var frac = isNum(step) && isNum(steps) && steps > 0 ? Math.max(0, Math.min(1, step / steps)) : 0;
    $('m-bar').style.width = (frac * 100).toFixed(1) + '%';
    var msg = field(m, ['message']);
    setText('m-message', typeof msg === 'string' ? msg : '');
  }

  function renderEvents(s) {
    var ev = field(s, ['events']);
    var list = Array.isArray(ev) ? ev.slice(-MAX_EVENTS).reverse() : [];
    var box = $('events');
    list.forEach(function (e, i) {
      var li = box.children[i];
      if (!li) {
        li = document.createElement('li');
        box.appendChild(li);
      }
      var text = typeof e === 'string' ? e : JSON.stringify(e);
      if (li.textContent !== text) li.textContent = text;
    });
    while (box.children.length > list.length) box.removeChild(box.lastChild);
  }

  function renderGains(s) {
    var params = field(s, ['params']);
    GAINS.forEach(function (g) { prefill($('in-' + g), field(params, [g])); });
  }

  // A field follows the vehicle's value until the operator edits it.
  function prefill(input, v) {
    if (!input || input.dataset.dirty || document.activeElement === input) return;
    // float32 on the wire: 7 significant digits say what the vehicle holds (750.85, not 750.849976).
    var text = isNum(v) ? String(Number(v.toPrecision(7))) : '';
    if (input.value !== text) input.value = text;
  }

  function markDirty(e) { e.target.dataset.dirty = '1'; }

  // ---- commands ----

  function showReply(action, reply) {
    var box = $('replies');
    var li = document.createElement('li');
    li.className = reply.ok ? 'ok' : 'fail';
    var msg = typeof reply.message === 'string' && reply.message ? reply.message : (reply.ok ? 'done' : 'failed');
    li.textContent = (reply.ok ? '✓ ' : '✗ ') + action + ': ' + msg;
    box.insertBefore(li, box.firstChild);
    while (box.children.length > MAX_REPLIES) box.removeChild(box.lastChild);
  }

  // Resolves to the station's reply {ok, message}, or a local one when the request failed.
  function sendCommand(body) {
    return fetch(api('/api/command'), {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify(body),
      cache: 'no-store',
    }).then(function (res) {
      return res.text().then(function (text) {
        var reply;
        try { reply = JSON.parse(text); } catch (e) { reply = null; }
        if (!reply || typeof reply !== 'object') reply = { ok: false, message: 'HTTP ' + res.status + ': ' + text.trim() };
        if (typeof reply.ok !== 'boolean') reply.ok = res.ok;
        return reply;
      });
    }).catch(function (err) {
      return { ok: false, message: 'no answer from the station (' + err.message + ')' };
    }).then(function (reply) {
      showReply(body.action, reply);
      return reply;
    });
  }

  function readNumber(id, label, optional) {
    var text = $(id).value.trim();
    if (text === '' && optional) return { skip: true };
    var v = Number(text);
    if (text === '' || !isFinite(v)) return { error: label + ' is not a number' };
    return { value: v };
  }

  function withButton(btn, promise) {
    btn.disabled = true;
    return promise.then(function (r) { btn.disabled = false; return r; });
  }

  function onSetpoint(e) {
    e.preventDefault();
    var d = readNumber('in-depth', 'depth setpoint', true);
    var y = readNumber('in-yaw', 'heading setpoint', true);
    var err = d.error || y.error;
    if (!err && d.skip && y.skip) err = 'enter a depth or a heading setpoint';
    if (err) { showReply('setpoint', { ok: false, message: err }); return; }
    var body = { action: 'setpoint' };
    if (!d.skip) body.depth = d.value;
    if (!y.skip) body.yaw = y.value;
    withButton($('btn-sp'), sendCommand(body)).then(function (r) {
      if (r.ok) { delete $('in-depth').dataset.dirty; delete $('in-yaw').dataset.dirty; }
    });
  }

  // One param command per changed gain, one after another.
  async function onGains(e) {
    e.preventDefault();
    var btn = $('btn-gains');
    var params = field(last, ['params']) || {};
    var todo = [];
    for (var i = 0; i < GAINS.length; ++i) {
      var g = GAINS[i];
      var r = readNumber('in-' + g, g, true);
      if (r.skip) continue;
      if (r.error) { showReply('param', { ok: false, message: r.error }); return; }
      if (field(params, [g]) !== r.value) todo.push({ name: g, value: r.value });
    }
    if (!todo.length) { showReply('param', { ok: true, message: 'no gain changed' }); return; }
    btn.disabled = true;
    for (var j = 0; j < todo.length; ++j) {
      var reply = await sendCommand({ action: 'param', name: todo[j].name, value: todo[j].value });
      if (reply.ok) delete $('in-' + todo[j].name).dataset.dirty;
    }
    btn.disabled = false;
  }

  function bindControls() {
    $('btn-arm').addEventListener('click', function (e) { withButton(e.target, sendCommand({ action: 'arm' })); });
    $('btn-disarm').addEventListener('click', function (e) { withButton(e.target, sendCommand({ action: 'disarm' })); });
    $('sel-mode').addEventListener('change', markDirty);
    $('btn-mode').addEventListener('click', function (e) {
      var sel = $('sel-mode');
      if (!sel.value) { showReply('mode', { ok: false, message: 'choose a mode first' }); return; }
      withButton(e.target, sendCommand({ action: 'mode', mode: sel.value })).then(function () { delete sel.dataset.dirty; });
    });
    $('form-sp').addEventListener('submit', onSetpoint);
    $('form-gains').addEventListener('submit', onGains);
    ['in-depth', 'in-yaw'].concat(GAINS.map(function (g) { return 'in-' + g; })).forEach(function (id) {
      $(id).addEventListener('input', markDirty);
    });
    $('btn-m-start').addEventListener('click', function (e) { withButton(e.target, sendCommand({ action: 'mission', run: true })); });
    $('btn-m-stop').addEventListener('click', function (e) { withButton(e.target, sendCommand({ action: 'mission', run: false })); });
  }

  // ---- self-test for headless runs: ?selftest=setpoint&depth=D ----

  function runSelftest(s) {
    if (selftest.kind !== 'setpoint') return;
    var body = document.body;
    if (selftest.phase === 'idle') {
      if (!isNum(selftest.depth)) {
        body.dataset.selftest = 'setpoint-failed: depth is not a number';
        selftest.phase = 'done';
        return;
      }
      selftest.phase = 'sent';
      body.dataset.selftest = 'setpoint-sent';
      sendCommand({ action: 'setpoint', depth: selftest.depth }).then(function (reply) {
        if (reply.ok) {
          selftest.phase = 'awaiting';
        } else {
          selftest.phase = 'done';
          body.dataset.selftest = 'setpoint-failed: ' + reply.message;
        }
      });
    } else if (selftest.phase === 'awaiting') {
      var sp = field(s, ['vehicle', 'depth_sp_m']);
      if (isNum(sp) && Math.abs(sp - selftest.depth) <= 0.01) {
        selftest.phase = 'done';
        body.dataset.selftest = 'setpoint-ok';
      }
    }
  }

  // ---- polling ----

  function render(s) {
    renderStatus(s);
    renderVehicle(s);
    renderTurbidity(s);
    renderLink(s);
    renderFlags(s);
    renderMission(s);
    renderEvents(s);
    renderGains(s);
  }

  async function poll() {
    var started = Date.now();
    try {
      var res = await fetch(api('/api/state'), { cache: 'no-store' });
      if (!res.ok) {
        var text = await res.text();
        setText('poll', 'station: HTTP ' + res.status + (text ? ' ' + text.trim().slice(0, 80) : ''));
        $('poll').className = 'topbar-item poll bad';
      } else {
        var s = await res.json();
        last = s;
        ++snapshots;
        render(s);
        var drawn = updateCharts(s);
        document.body.dataset.chartPoints = String(drawn.depth);
        document.body.dataset.turbidityPoints = String(drawn.turbidity);
        document.body.dataset.trackPoints = String(drawTrack(s));
        setText('poll', 'live');
        $('poll').className = 'topbar-item poll good';
        runSelftest(s);
      }
    } catch (err) {
      setText('poll', 'station unreachable');
      $('poll').className = 'topbar-item poll bad';
    }
    document.body.dataset.snapshots = String(snapshots);
    ['chartPoints', 'turbidityPoints', 'trackPoints'].forEach(function (k) {
      if (!document.body.dataset[k]) document.body.dataset[k] = '0';
    });
    setTimeout(poll, Math.max(0, POLL_MS - (Date.now() - started)));
  }

  function start() {
    document.body.dataset.snapshots = '0';
    try {
      initCharts();
    } catch (err) {
      charts = {};
      setText('poll', 'charts failed: ' + err.message);
    }
    window.addEventListener('resize', function () { if (last) drawTrack(last); });
    bindControls();
    poll();
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
