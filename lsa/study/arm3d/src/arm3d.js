// The CR5 scene drawn in the browser (lsa.study.arm3d): an anywidget module. The kernel sends the URDF,
// the scene (table, goal boxes and their colours, camera) once, then now and then a binary `frame`:
// [number, q1..q6, tool x, y, z, and their rates], which the browser carries on between frames.
import {
  AmbientLight, BoxGeometry, Color, DirectionalLight, Mesh, MeshLambertMaterial, PerspectiveCamera,
  Scene, SphereGeometry, SRGBColorSpace, Vector3, WebGLRenderer,
} from 'three';
import URDFLoader from 'urdf-loader';

function report(model, key, value) {
  model.set(key, value);
  model.save_changes();
}

// colours are given as pybullet takes them, sRGB 0-1 (three.js would read plain numbers as linear)
const srgb = (r, g, b) => new Color().setRGB(r, g, b, SRGBColorSpace);

function box(size, colour, position) {
  const mesh = new Mesh(new BoxGeometry(...size), new MeshLambertMaterial({ color: srgb(...colour) }));
  mesh.position.set(...position);
  return mesh;
}

// "Goal i" on a white tag with a leader line, as lsa.study.live.label_goals writes them on the picture:
// Goal 0 (the left box) up and to its left, the others to their right.
function makeLabel(layer, text, index) {
  const tag = document.createElement('div');
  tag.className = 'lsa-arm3d-label';
  tag.textContent = text;
  tag.style.cssText = 'position:absolute;padding:1px 5px;background:#fff;border:1px solid #222;'
    + 'font:600 15px sans-serif;color:#111;white-space:nowrap;pointer-events:none';
  const line = document.createElementNS('http://www.w3.org/2000/svg', 'line');
  line.setAttribute('stroke', '#222');
  line.setAttribute('stroke-width', '2');
  layer.svg.appendChild(line);
  layer.div.appendChild(tag);
  return { tag, line, index };
}

function placeLabel(label, x, y) {
  const w = label.tag.offsetWidth, h = label.tag.offsetHeight;
  const left = label.index === 0 ? x - 30 - w : x + 30;
  const top = label.index === 0 ? y - 40 - h : y - 10;
  label.tag.style.left = `${left}px`;
  label.tag.style.top = `${top}px`;
  label.line.setAttribute('x1', x);
  label.line.setAttribute('y1', y - 2);
  label.line.setAttribute('x2', label.index === 0 ? left + w : left);
  label.line.setAttribute('y2', top + h);
}

function render({ model, el }) {
  const scene = model.get('scene');
  const [width, height] = scene.size;
  const root = document.createElement('div');
  root.className = 'lsa-arm3d';
  root.style.cssText = `position:relative;width:${width}px;height:${height}px;overflow:hidden`;
  el.appendChild(root);
  let renderer;
  try {
    renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (err) {
    report(model, 'error', 'no WebGL');
    return () => {};
  }
  try {
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    renderer.setSize(width, height);
    root.appendChild(renderer.domElement);
    const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    svg.setAttribute('width', width);
    svg.setAttribute('height', height);
    svg.style.cssText = 'position:absolute;left:0;top:0;pointer-events:none';
    const div = document.createElement('div');
    div.style.cssText = 'position:absolute;left:0;top:0;width:100%;height:100%;pointer-events:none';
    const banner = document.createElement('div');
    banner.className = 'lsa-arm3d-banner';
    banner.style.cssText = 'position:absolute;left:0;top:0;right:0;padding:8px 12px;background:#f2efe9;'
      + 'font:16px sans-serif;color:#333;pointer-events:none';
    const showBanner = () => {
      banner.textContent = model.get('banner');
      banner.style.display = model.get('banner') ? 'block' : 'none';
    };
    showBanner();
    model.on('change:banner', showBanner);
    root.append(svg, div, banner);

    const world = new Scene();
    world.background = srgb(...scene.background);
    world.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2.0);
    sun.position.set(...scene.light);
    world.add(sun);
    const cam = scene.camera;
    // the same camera as pybullet's TinyRenderer view (lsa.sim.worlds.arm.CAMERA): vertical fov, z up
    const camera = new PerspectiveCamera(cam.fov, width / height, cam.near, cam.far);
    camera.up.set(...cam.up);
    camera.position.set(...cam.eye);
    camera.lookAt(new Vector3(...cam.target));
    camera.updateMatrixWorld();

    const table = scene.table;
    world.add(box(table.size, table.colour, table.centre));
    const labels = [];
    const tops = [];
    scene.goals.forEach((g, i) => {
      world.add(box([g.size, g.size, g.size], g.colour, g.centre));
      tops.push(new Vector3(g.centre[0], g.centre[1], g.centre[2] + g.size / 2));
      labels.push(makeLabel({ svg, div }, g.label, i));
    });
    const robot = new URDFLoader().parse(model.get('urdf'));
    robot.traverse((o) => {
      if (o.isMesh && o.material) {
        const c = o.material.color;  // urdf-loader set the URDF's rgba as linear
        o.material = new MeshLambertMaterial({ color: srgb(c.r, c.g, c.b) });
      }
    });
    world.add(robot);
    const joints = scene.joints;
    const tool = new Mesh(new SphereGeometry(0.008, 16, 12), new MeshLambertMaterial({ color: srgb(0.82, 0.29, 0.36) }));
    world.add(tool);

    // A frame (lsa.study.arm3d.frame_message) is 19 float32: its number, the six joint angles and the tool point,
    // then their rates per second. The kernel sends one only when this carrying-on strays from the arm, so between
    // frames the pose moves on at the last frame's rates, for at most scene.horizon s; a new frame is eased into over
    // BLEND ms from what is on screen. Frames that arrive faster than the screen repaints are dropped: the newest wins.
    const n = joints.length + 3;
    const horizon = 1000 * (scene.horizon ?? 0.6);
    const BLEND = 100;
    let shown = null;  // the pose on screen: six joint angles, then the tool point
    let base = null, rate = null, offset = null, t0 = 0;
    let pending = false;
    const decode = (value) => {
      if (!value) return null;
      // a binary trait arrives as a DataView (ipywidgets 8); copied out, as its offset need not be 4-aligned
      const bytes = ArrayBuffer.isView(value) ? value.buffer.slice(value.byteOffset, value.byteOffset + value.byteLength)
        : value instanceof ArrayBuffer ? value : null;
      if (!bytes || bytes.byteLength !== 4 * (1 + 2 * n)) return null;
      return new Float32Array(bytes);
    };
    const pose = (now) => {
      if (!base) return null;
      const ahead = Math.min(Math.max(0, now - t0), horizon) / 1000;
      const fade = Math.max(0, 1 - (now - t0) / BLEND);
      return base.map((v, k) => v + rate[k] * ahead + offset[k] * fade);
    };
    const moving = (now) => base && (now - t0 < BLEND || (now - t0 < horizon && rate.some((v) => v !== 0)));
    const paint = (now) => {
      pending = false;
      shown = pose(now);
      if (shown) {
        joints.forEach((name, j) => robot.setJointValue(name, shown[j]));
        tool.position.set(...shown.slice(joints.length));
      }
      tool.visible = shown !== null;
      renderer.render(world, camera);
      tops.forEach((p, i) => {
        const v = p.clone().project(camera);
        placeLabel(labels[i], (v.x + 1) / 2 * width, (1 - v.y) / 2 * height);
      });
      if (moving(now)) request();
    };
    const request = () => {
      if (!pending) {
        pending = true;
        requestAnimationFrame((now) => {
          try { paint(now); } catch (err) { report(model, 'error', `drawing failed: ${err.message || err}`); }
        });
      }
    };
    const arrived = () => {
      const frame = decode(model.get('frame'));
      if (!frame) return;
      const now = performance.now();
      const next = Array.from(frame.subarray(1, 1 + n));
      // a new trial, or after a pause: no easing
      const on = shown && base && now - t0 < horizon + 1000 ? pose(now) : next;
      base = next;
      rate = Array.from(frame.subarray(1 + n));
      offset = on.map((v, k) => v - next[k]);
      t0 = now;
      root.dataset.frame = String(frame[0]);  // the newest frame number, for tests and the curious
      request();
    };
    arrived();
    model.on('change:frame', arrived);
    requestAnimationFrame((now) => {
      try { paint(now); report(model, 'ready', true); } catch (err) { report(model, 'error', `drawing failed: ${err.message || err}`); }
    });
    return () => {
      model.off('change:frame', arrived);
      model.off('change:banner', showBanner);
      renderer.dispose();
    };
  } catch (err) {
    report(model, 'error', `the 3D scene could not be built: ${err.message || err}`);
    return () => {};
  }
}

export default { render };
