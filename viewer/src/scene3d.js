// The 3D scene: one mesh per shape owner (z up, world metres, as in the trace), moved to each
// frame's poses, and the frame's sight lines drawn as arrows (green: seen, red: blocked).
import * as THREE from 'three';

import { ownerKey } from './trace.js';

const kStaticColour = 0xb8a98f;
const kRootColour = 0x6f8fb3;
const kOtherAgentColour = 0xe0b48a;
// Objects take these in the order they first appear: distinct from bodies and from each other.
const kObjectPalette = [0xd4202a, 0xf2c500, 0x1f9e89, 0x8e44ad, 0xf07818, 0x2f6fdf, 0x7a4a1e];
export const kSeenColour = 0x18b83a;
export const kBlockedColour = 0xe0201a;

function geometryOf(shape) {
  switch (shape.primitive) {
    case 'box':
      return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 24, 16);
    case 'cylinder':
      // three's cylinders and capsules stand along y; the trace's along local z.
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 24).rotateX(
        Math.PI / 2,
      );
    case 'capsule':
      return new THREE.CapsuleGeometry(shape.radius, shape.length, 6, 16).rotateX(Math.PI / 2);
    default:
      return new THREE.SphereGeometry(0.02);
  }
}

function place(object, shape) {
  const [w, x, y, z] = shape.rotation;
  object.position.set(shape.position[0], shape.position[1], shape.position[2]);
  object.quaternion.set(x, y, z, w);
}

function vector(p) {
  return new THREE.Vector3(p[0], p[1], p[2]);
}

/** The scene of a trace: meshes, lights, a floor, and the arrows of the current frame. */
export class TraceScene {
  constructor(trace) {
    this.trace = trace;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xeef1f4);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, -3, 6);
    this.scene.add(sun);
    this.meshes = new Map(); // owner key -> mesh
    this.objectColours = new Map();
    this.arrows = new THREE.Group();
    this.scene.add(this.arrows);

    for (const shape of trace.staticShapes) this.meshFor(shape).visible = true;
    const bounds = new THREE.Box3();
    for (const shape of trace.staticShapes) bounds.expandByObject(this.meshFor(shape));
    for (const frame of trace.frames.slice(0, 1)) {
      for (const shape of frame.shapes) bounds.expandByPoint(vector(shape.position));
    }
    if (bounds.isEmpty()) bounds.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
    this.bounds = bounds;
    const size = bounds.getSize(new THREE.Vector3());
    const floor = new THREE.Mesh(
      new THREE.PlaneGeometry(size.x + 4, size.y + 4),
      new THREE.MeshLambertMaterial({ color: 0xd9d6cf }),
    );
    const centre = bounds.getCenter(new THREE.Vector3());
    floor.position.set(centre.x, centre.y, -0.001);
    this.scene.add(floor);
  }

  colourOf(owner) {
    if (owner.kind === 'static') return kStaticColour;
    if (owner.kind === 'agent') return owner.name === this.trace.root ? kRootColour : kOtherAgentColour;
    if (!this.objectColours.has(owner.name)) {
      this.objectColours.set(owner.name, kObjectPalette[this.objectColours.size % kObjectPalette.length]);
    }
    return this.objectColours.get(owner.name);
  }

  meshFor(shape) {
    const key = ownerKey(shape.owner);
    let mesh = this.meshes.get(key);
    if (!mesh) {
      mesh = new THREE.Mesh(
        geometryOf(shape),
        new THREE.MeshLambertMaterial({ color: this.colourOf(shape.owner) }),
      );
      mesh.userData.owner = shape.owner;
      this.meshes.set(key, mesh);
      this.scene.add(mesh);
    }
    place(mesh, shape);
    return mesh;
  }

  /** Poses every shape as on frame `index` and draws that frame's sight lines. */
  showFrame(index) {
    const frame = this.trace.frames[index];
    for (const [, mesh] of this.meshes) {
      if (mesh.userData.owner.kind !== 'static') mesh.visible = false;
    }
    for (const shape of frame?.shapes ?? []) this.meshFor(shape).visible = true;
    this.drawSightLines(frame);
  }

  /** Hides (or shows again) the body of `agent`, so that its own eyes can look out of it. */
  setBodyHidden(agent, hidden) {
    for (const [, mesh] of this.meshes) {
      const owner = mesh.userData.owner;
      if (owner.kind === 'agent' && owner.name === agent) mesh.userData.hiddenBody = hidden;
    }
  }

  applyHidden() {
    for (const [, mesh] of this.meshes) {
      if (mesh.userData.hiddenBody) mesh.visible = false;
    }
  }

  // What a derived sight line hits first on its way, the target and the looker excluded.
  firstBlocker(line) {
    const from = vector(line.from);
    const to = vector(line.to);
    const direction = to.clone().sub(from);
    const length = direction.length();
    const ray = new THREE.Raycaster(from, direction.normalize(), 0, length);
    const candidates = [...this.meshes.values()].filter((mesh) => {
      const owner = mesh.userData.owner;
      if (!mesh.visible && !mesh.userData.hiddenBody) return false;
      if (owner.kind === 'object' && owner.name === line.target.name) return false;
      return !(owner.kind === 'agent' && owner.name === line.path[line.path.length - 1]);
    });
    const hit = ray.intersectObjects(candidates, false)[0];
    return hit ? { point: hit.point.toArray(), owner: hit.object.userData.owner } : null;
  }

  drawSightLines(frame) {
    this.arrows.clear();
    this.lines = [];
    if (!frame) return;
    for (const line of frame.sight_lines ?? []) {
      if (!line.from || !line.to) continue;
      let blockedAt = line.blocked_at;
      let blocker = line.blocker;
      if (!line.visible && line.derived) {
        const hit = this.firstBlocker(line);
        blockedAt = hit?.point ?? null;
        blocker = hit?.owner ?? null;
      }
      this.lines.push({ ...line, blocked_at: blockedAt, blocker });
      const from = vector(line.from);
      const end = line.visible || !blockedAt ? vector(line.to) : vector(blockedAt);
      const direction = end.clone().sub(from);
      const length = direction.length();
      if (length < 1e-6) continue;
      const colour = line.visible ? kSeenColour : kBlockedColour;
      const head = Math.min(0.12, length * 0.3);
      this.arrows.add(
        new THREE.ArrowHelper(direction.normalize(), from, length, colour, head, head * 0.5),
      );
      if (!line.visible) {
        // The rest of the way, faint: where the line would have gone.
        const rest = new THREE.BufferGeometry().setFromPoints([end, vector(line.to)]);
        const dashes = new THREE.LineDashedMaterial({
          color: colour,
          dashSize: 0.05,
          gapSize: 0.04,
          transparent: true,
          opacity: 0.5,
        });
        const dashed = new THREE.Line(rest, dashes);
        dashed.computeLineDistances();
        this.arrows.add(dashed);
        if (blockedAt) {
          const mark = new THREE.Mesh(
            new THREE.SphereGeometry(0.025, 12, 8),
            new THREE.MeshBasicMaterial({ color: colour }),
          );
          mark.position.copy(vector(blockedAt));
          this.arrows.add(mark);
        }
      }
    }
  }

  /** The mesh of object `name` on the current frame, or undefined. */
  objectMesh(name) {
    return this.meshes.get(ownerKey({ kind: 'object', name }));
  }
}
