// The page's cameras: an overview to orbit, an agent's eyes (its pose, forward, up and field of
// view on the frame), and a reveal camera on the far side of the robot from that agent, which
// shows what the robot's body hides from them (the paper's Fig. 3, right column).
import * as THREE from 'three';

function vector(p) {
  return new THREE.Vector3(p[0], p[1], p[2]);
}

/** The camera names a trace offers, in menu order. */
export function cameraNames(trace) {
  const names = ['overview'];
  for (const agent of trace.others) names.push(`eyes:${agent}`);
  for (const agent of trace.others) names.push(`reveal:${agent}`);
  if (trace.root) names.push(`eyes:${trace.root}`);
  return names;
}

/** The label of a camera name in the menu. */
export function cameraLabel(name) {
  const [kind, agent] = name.split(':');
  if (kind === 'eyes') return `${agent}'s eyes`;
  if (kind === 'reveal') return `reveal (what ${agent} cannot see)`;
  return 'overview (drag to orbit)';
}

// Three's perspective cameras take the vertical field of view; the trace gives the horizontal.
function verticalFov(horizontalDeg, aspect) {
  const half = (Math.min(horizontalDeg, 170) * Math.PI) / 360;
  return (2 * Math.atan(Math.tan(half) / aspect) * 180) / Math.PI;
}

/** The root agent's torso (or first shape) on `frame`: what the reveal camera looks at. */
function rootCentre(trace, frame) {
  const parts = frame.shapes.filter((s) => s.owner.kind === 'agent' && s.owner.name === trace.root);
  if (parts.length === 0) return null;
  const centre = new THREE.Vector3();
  for (const part of parts) centre.add(vector(part.position));
  return centre.divideScalar(parts.length);
}

/** Points `camera` as `name` sees frame `frame`; returns the agent whose body to hide, if any. */
export function aimCamera(camera, name, trace, frame, aspect) {
  const [kind, agent] = name.split(':');
  const eye = frame.eyes.find((e) => e.agent === agent);
  if (kind === 'eyes' && eye) {
    camera.position.copy(vector(eye.position));
    camera.up.copy(vector(eye.up ?? [0, 0, 1]));
    camera.lookAt(vector(eye.position).add(vector(eye.forward)));
    camera.fov = verticalFov(eye.fov_deg ?? 100, aspect);
    camera.near = 0.05;
    camera.far = Math.max(eye.range ?? 50, 1);
    camera.updateProjectionMatrix();
    return agent;
  }
  if (kind === 'reveal' && eye) {
    const target = rootCentre(trace, frame) ?? vector(eye.position).add(vector(eye.forward));
    const away = target.clone().sub(vector(eye.position));
    away.z = 0;
    if (away.lengthSq() < 1e-9) away.set(1, 0, 0);
    away.normalize();
    camera.position.copy(target.clone().addScaledVector(away, 2.2));
    camera.position.z = Math.max(eye.position[2] + 0.4, target.z + 0.6);
    camera.up.set(0, 0, 1);
    camera.lookAt(target);
    camera.fov = 50;
    camera.near = 0.05;
    camera.far = 100;
    camera.updateProjectionMatrix();
    return null;
  }
  return null;
}

/** Places the overview camera above and in front of the scene's bounds. */
export function overviewCamera(camera, bounds, controls) {
  const centre = bounds.getCenter(new THREE.Vector3());
  const size = bounds.getSize(new THREE.Vector3());
  const reach = Math.max(size.x, size.y, 2);
  camera.up.set(0, 0, 1);
  camera.position.set(centre.x, centre.y - reach * 0.9, centre.z + reach * 0.9);
  camera.fov = 50;
  camera.near = 0.05;
  camera.far = 200;
  camera.lookAt(centre);
  camera.updateProjectionMatrix();
  if (controls) {
    controls.target.copy(centre);
    controls.update();
  }
}
