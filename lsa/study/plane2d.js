// The 2D workspace drawn in the browser (lsa.study.views.PlaneView): an anywidget module, plain canvas, no
// dependencies. The kernel sends the scene (walls, goals, labels) once, then now and then a binary `frame`:
// [number, trail, agent, x, y, vx, vy] as float32, which the browser carries on between frames at its rates,
// drawing the trail as it goes; `overlay` (the teaching overlay, lsa.study.views.overlay_message) comes with a
// frame while it is on, `fan` (its candidates around the axis) once, and `trail` (the kernel's whole trail) when a
// trial pauses or ends, so that the picture then is exactly the kernel's.

const FLOATS = 7;

function decode(value, length) {
  if (!value) return null;
  // a binary trait arrives as a DataView (ipywidgets 8); copied out, as its offset need not be 4-aligned
  const bytes = ArrayBuffer.isView(value) ? value.buffer.slice(value.byteOffset, value.byteOffset + value.byteLength)
    : value instanceof ArrayBuffer ? value : null;
  if (!bytes || (length && bytes.byteLength !== 4 * length) || bytes.byteLength % 4) return null;
  return new Float32Array(bytes);
}

function render({ model, el }) {
  const scene = model.get('scene');
  const [width, height] = scene.size;
  const canvas = document.createElement('canvas');
  canvas.width = width;  // the world's pixels; CSS scales the canvas on screen
  canvas.height = height;
  canvas.className = 'lsa-plane2d';
  canvas.style.cssText = `display:block;width:${scene.css[0]}px;height:${scene.css[1]}px`;
  el.appendChild(canvas);
  const c = canvas.getContext('2d');
  const horizon = 1000 * scene.horizon;
  const dt = scene.dt;

  let base = null, t0 = 0, trailId = -1, agent = false;
  let trail = [];  // [frame time, x, y]: the kernel's frames and the positions carried on between them
  let pending = false;

  const position = (now) => {
    const ahead = Math.min(Math.max(0, now - t0), horizon) / 1000;
    return [base[3] + base[5] * ahead, base[4] + base[6] * ahead, base[0] + ahead / dt];
  };
  const moving = (now) => base && agent && now - t0 < horizon && (base[5] !== 0 || base[6] !== 0);
  const remember = (time, x, y) => {
    const last = trail[trail.length - 1];
    if (!last || Math.hypot(x - last[1], y - last[2]) > 0.25) trail.push([time, x, y]);
    while (trail.length && trail[0][0] < time - scene.trail) trail.shift();
  };

  const overlayOn = (f, x, y) => {
    const o = { theta_star: f[0], beta: f[1], legibility: f[2], lam: f[3], a_r: [f[4], f[5]], belief: Array.from(f.subarray(9)) };
    o.belief.forEach((b, i) => {
      c.fillStyle = scene.colours[i % scene.colours.length];
      c.fillRect(20, 20 + 26 * i, 200 * b, 18);
      c.fillStyle = '#222';
      c.font = '14px sans-serif';
      c.fillText(`b(goal ${i}) = ${b.toFixed(2)}` + (i === o.theta_star ? "  ← robot's guess θ*" : ''),
        230, 34 + 26 * i);
    });
    const sign = o.legibility < 0 ? '-' : '+';
    c.fillText(`β = ${o.beta.toFixed(2)} (your share)   L(a_R) = ${sign}${Math.abs(o.legibility).toFixed(3)} nats   `
      + `λ = ${o.lam}`, 20, 40 + 26 * o.belief.length);
    const ray = (a, scale) => { c.beginPath(); c.moveTo(x, y); c.lineTo(x + scale * a[0], y + scale * a[1]); c.stroke(); };
    const [ux, uy] = [f[7], f[8]];
    const local = decode(model.get('fan')) || [];
    const fan = [];
    if (f[6] === 1) {  // the fixed set turned onto the axis u toward θ*
      for (let k = 0; k + 1 < local.length; k += 2) fan.push([local[k] * ux - local[k + 1] * uy, local[k] * uy + local[k + 1] * ux]);
    } else if (f[6] === 2) {
      fan.push([ux, uy]);  // the one landing move
    }
    c.strokeStyle = '#edae49';
    c.lineWidth = 1;
    fan.forEach((a) => ray(a, 1.2));
    c.strokeStyle = '#00798c';
    c.lineWidth = 3;
    ray(o.a_r, 1.6);
  };

  const paint = (now) => {
    pending = false;
    let x = null, y = null;
    if (base && agent) {
      [x, y] = position(now);
      remember(position(now)[2], x, y);
    }
    c.clearRect(0, 0, width, height);
    c.fillStyle = '#fbfbf8';
    c.fillRect(0, 0, width, height);
    c.strokeStyle = '#3d3d3d';
    c.lineWidth = 4;
    c.strokeRect(0, 0, width, height);
    scene.goals.forEach((g, i) => {
      c.fillStyle = g.colour;
      c.globalAlpha = 0.35;
      c.beginPath();
      c.arc(g.x, g.y, scene.goal_radius, 0, 2 * Math.PI);
      c.fill();
      c.globalAlpha = 1.0;
      c.font = '16px sans-serif';
      c.fillStyle = '#222';
      c.fillText(g.label, g.x + 24, g.y + g.label_dy);
    });
    if (trail.length > 1) {
      c.strokeStyle = '#9aa5ad';
      c.lineWidth = 2;
      c.beginPath();
      trail.forEach(([, px, py], k) => (k ? c.lineTo(px, py) : c.moveTo(px, py)));
      c.stroke();
    }
    const o = decode(model.get('overlay'));
    if (agent && o && o.length > 9) overlayOn(o, x, y);
    if (agent) {
      c.fillStyle = '#d1495b';
      c.beginPath();
      c.arc(x, y, scene.agent_radius, 0, 2 * Math.PI);
      c.fill();
    }
    canvas.dataset.frame = base ? String(base[0]) : '';  // the newest frame number, for tests and the curious
    if (moving(now)) request();
  };
  const request = () => {
    if (!pending) {
      pending = true;
      requestAnimationFrame(paint);
    }
  };
  const arrived = () => {
    const frame = decode(model.get('frame'), FLOATS);
    if (!frame) return;
    if (frame[1] !== trailId) {  // a new trial: its trail starts here
      trail = [];
      trailId = frame[1];
    }
    base = Array.from(frame);
    agent = base[2] > 0;
    t0 = performance.now();
    if (agent) remember(base[0], base[3], base[4]);
    request();
  };
  const whole = () => {  // the kernel's trail as it is: [trail, x0, y0, x1, y1, ...]
    const t = decode(model.get('trail'));
    if (!t || !t.length || t[0] !== trailId) return;
    trail = [];
    const last = base ? base[0] : 0, n = (t.length - 1) / 2;  // one state per control frame, the newest last
    for (let k = 0; k < n; k += 1) trail.push([last - (n - 1 - k), t[1 + 2 * k], t[2 + 2 * k]]);
    request();
  };
  arrived();
  whole();
  model.on('change:frame', arrived);
  model.on('change:trail', whole);
  model.on('change:overlay', request);
  return () => {
    model.off('change:frame', arrived);
    model.off('change:trail', whole);
    model.off('change:overlay', request);
  };
}

export default { render };
