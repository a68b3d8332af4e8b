// The page `selfsim view` writes: the trace inlined in it, replayed in 3D (docs/viewer.md).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { aimCamera, cameraLabel, cameraNames, overviewCamera } from './cameras.js';
import { renderActionBars, renderGoals, renderSightLines, SearchPanel } from './panels.js';
import { TraceScene } from './scene3d.js';
import { readTrace } from './trace.js';

function start() {
  const raw = JSON.parse(document.getElementById('selfsim-trace').textContent);
  const trace = readTrace(raw);
  document.title = `selfsim view: ${trace.scene}${trace.kind ? ` (${trace.kind})` : ''}`;
  document.getElementById('title').textContent =
    `${trace.scene} — ${trace.frames.length} frames at ${trace.frameRate} fps` +
    (trace.kind ? ` — ${trace.kind}` : '');

  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  view.append(renderer.domElement);
  const world = new TraceScene(trace);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.05, 200);
  const controls = new OrbitControls(camera, renderer.domElement);
  overviewCamera(camera, world.bounds, controls);

  const slider = document.getElementById('frame');
  const frameLabel = document.getElementById('frame-label');
  const play = document.getElementById('play');
  const cameraMenu = document.getElementById('camera');
  const sightToggle = document.getElementById('sight-lines');
  slider.max = String(Math.max(trace.frames.length - 1, 0));
  for (const name of cameraNames(trace)) {
    cameraMenu.append(new Option(cameraLabel(name), name));
  }
  renderActionBars(document.getElementById('action-bars'), trace);

  const state = { index: 0, camera: 'overview', playing: false };

  function render() {
    const width = view.clientWidth;
    const height = view.clientHeight;
    renderer.setSize(width, height, false);
    camera.aspect = width / Math.max(height, 1);
    const frame = trace.frames[state.index];
    world.setBodyHidden(trace.root, false);
    for (const agent of trace.agents) world.setBodyHidden(agent, false);
    world.showFrame(state.index);
    // Seen end-on from the eyes they start at, the sight lines would only hide what is seen.
    world.arrows.visible = sightToggle.checked && !state.camera.startsWith('eyes:');
    if (state.camera === 'overview' || !frame) {
      controls.enabled = true;
      camera.updateProjectionMatrix();
    } else {
      controls.enabled = false;
      const hidden = aimCamera(camera, state.camera, trace, frame, camera.aspect);
      if (hidden) {
        world.setBodyHidden(hidden, true);
        world.applyHidden();
      }
    }
    renderer.render(world.scene, camera);
    renderSightLines(document.getElementById('sight-list'), world.lines, frame?.derivedSight, trace.root);
  }

  function setFrame(index) {
    state.index = Math.min(Math.max(index, 0), Math.max(trace.frames.length - 1, 0));
    slider.value = String(state.index);
    const frame = trace.frames[state.index];
    frameLabel.textContent = frame
      ? `frame ${frame.frame} · ${frame.time_s.toFixed(2)} s`
      : 'no frames';
    frameLabel.dataset.frame = frame ? String(frame.frame) : '';
    renderGoals(document.getElementById('goals'), frame);
    const running = (frame?.running ?? []).map((r) => `${r.action} ${r.params}`).join('; ');
    document.getElementById('running').textContent = running ? `running: ${running}` : '';
    render();
  }

  function setCamera(name) {
    if (state.camera !== 'overview' && name === 'overview') overviewCamera(camera, world.bounds, controls);
    state.camera = name;
    cameraMenu.value = name;
    render();
  }

  slider.addEventListener('input', () => setFrame(Number(slider.value)));
  cameraMenu.addEventListener('change', () => setCamera(cameraMenu.value));
  sightToggle.addEventListener('change', render);
  controls.addEventListener('change', () => {
    if (state.camera === 'overview') renderer.render(world.scene, camera);
  });
  window.addEventListener('resize', render);
  window.addEventListener('keydown', (event) => {
    if (event.target instanceof HTMLInputElement && event.target.type !== 'range') return;
    if (event.key === 'ArrowRight') setFrame(state.index + 1);
    if (event.key === 'ArrowLeft') setFrame(state.index - 1);
  });

  let last = 0;
  function tick(time) {
    if (!state.playing) return;
    if (time - last >= 1000 / trace.frameRate) {
      last = time;
      if (state.index + 1 >= trace.frames.length) {
        state.playing = false;
        play.textContent = '▶ play';
        return;
      }
      setFrame(state.index + 1);
    }
    requestAnimationFrame(tick);
  }
  play.addEventListener('click', () => {
    state.playing = !state.playing;
    play.textContent = state.playing ? '❚❚ pause' : '▶ play';
    if (state.playing) {
      if (state.index + 1 >= trace.frames.length) setFrame(0);
      requestAnimationFrame(tick);
    }
  });

  new SearchPanel(document.getElementById('search'), trace.search, null);

  setFrame(0);
  setCamera('overview');

  // For scripts and tests: where an object is on the screen of the current camera.
  window.selfsimViewer = {
    frameCount: trace.frames.length,
    cameras: cameraNames(trace),
    objectColour(name) {
      const mesh = world.objectMesh(name);
      return mesh ? mesh.material.color.getHex() : null;
    },
    screenBox(name) {
      const mesh = world.objectMesh(name);
      if (!mesh) return null;
      const box = new THREE.Box3().setFromObject(mesh);
      const rect = renderer.domElement.getBoundingClientRect();
      let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
      for (let i = 0; i < 8; ++i) {
        const corner = new THREE.Vector3(
          i & 1 ? box.max.x : box.min.x,
          i & 2 ? box.max.y : box.min.y,
          i & 4 ? box.max.z : box.min.z,
        ).project(camera);
        const x = ((corner.x + 1) / 2) * rect.width;
        const y = ((1 - corner.y) / 2) * rect.height;
        [x0, y0, x1, y1] = [Math.min(x0, x), Math.min(y0, y), Math.max(x1, x), Math.max(y1, y)];
      }
      return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
    },
  };
  document.body.dataset.ready = 'true';
}

start();
