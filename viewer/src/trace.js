// The trace as the page uses it: version 1 (shapes, sees, goals) and version 2 (eyes, sight
// lines, the search) read into one form, what is absent derived from what is there.

/** The key of a shape's owner: one mesh per key, kept from frame to frame. */
export function ownerKey(owner) {
  return `${owner.kind}/${owner.name}/${owner.part ?? ''}`;
}

/** The third column of a unit quaternion [w, x, y, z]'s matrix, and the others. */
export function quaternionAxes(rotation) {
  const [w, x, y, z] = rotation;
  return {
    x: [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)],
    y: [2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)],
    z: [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)],
  };
}

// An agent's eyes when the trace does not say (version 1): at its head shape (a link named
// like a head, else its highest shape), looking along the head's x axis, z up.
function derivedEyes(frame, agents) {
  const eyes = [];
  for (const agent of agents) {
    const parts = frame.shapes.filter((s) => s.owner.kind === 'agent' && s.owner.name === agent);
    if (parts.length === 0) continue;
    const head =
      parts.find((s) => /head/i.test(s.owner.part ?? '')) ??
      parts.reduce((a, b) => (b.position[2] > a.position[2] ? b : a));
    eyes.push({
      agent,
      position: head.position,
      forward: quaternionAxes(head.rotation).x,
      up: [0, 0, 1],
      fov_deg: 100,
      range: 12,
      derived: true,
    });
  }
  return eyes;
}

function centreOf(frame, name) {
  const shape = frame.shapes.find((s) => s.owner.kind === 'object' && s.owner.name === name);
  return shape ? shape.position : null;
}

// Sight lines when the trace does not say (version 1): from each agent the root models
// directly to every object, visible when its percepts hold the object. The page finds what
// blocks the others by casting a ray through its own meshes (scene3d.js).
function derivedSightLines(frame, eyes) {
  const lines = [];
  const objects = frame.shapes.filter((s) => s.owner.kind === 'object').map((s) => s.owner.name);
  for (const seen of frame.sees ?? []) {
    if (seen.path.length !== 1) continue;
    const eye = eyes.find((e) => e.agent === seen.path[0]);
    if (!eye) continue;
    const visible = new Set((seen.objects ?? []).map((o) => o.object));
    for (const name of objects) {
      lines.push({
        path: seen.path,
        goal: null,
        target: { kind: 'object', name },
        from: eye.position,
        to: centreOf(frame, name),
        visible: visible.has(name),
        blocked_at: null,
        blocker: null,
        derived: true,
      });
    }
  }
  return lines;
}

/** Reads the parsed trace into the page's form. */
export function readTrace(raw) {
  // A frame without shapes (--trace-shapes-every N) is drawn with the last frame's that had them.
  let lastShapes = [];
  const frames = (raw.frames ?? []).map((frame) => {
    lastShapes = frame.shapes ?? lastShapes;
    return { ...frame, shapes: lastShapes, ownShapes: frame.shapes !== undefined };
  });
  // Every agent of the run, in the order they first appear (in a replay they come and go).
  const agents = [];
  const seenShapes = new Set();
  for (const frame of frames) {
    if (seenShapes.has(frame.shapes)) continue;
    seenShapes.add(frame.shapes);
    for (const s of frame.shapes) {
      if (s.owner.kind === 'agent' && !agents.includes(s.owner.name)) agents.push(s.owner.name);
    }
    for (const eye of frame.eyes ?? []) {
      if (!agents.includes(eye.agent)) agents.push(eye.agent);
    }
  }
  // The root mind's owner; "" in a replay whose root is the all-seeing observer.
  const root = raw.agent ?? agents[0] ?? '';
  const prepared = frames.map((frame) => {
    const eyes = frame.eyes ?? derivedEyes(frame, agents);
    return {
      ...frame,
      eyes,
      sight_lines: frame.sight_lines ?? derivedSightLines(frame, eyes),
      derivedSight: frame.sight_lines === undefined,
    };
  });
  return {
    version: raw.version ?? 1,
    kind: raw.kind ?? null,
    goalsDeclared: raw.goals_declared ?? [],
    scene: raw.scene ?? '',
    frameRate: raw.frame_rate ?? 30,
    root,
    agents,
    others: agents.filter((a) => a !== root),
    staticShapes: raw.static_shapes ?? [],
    frames: prepared,
    actions: raw.actions ?? [],
    search: raw.search ?? null,
  };
}

/** The first frame (index) whose percepts for `path` hold `object`, or -1. */
export function firstSeen(trace, path, object) {
  const key = path.join('/');
  return trace.frames.findIndex((frame) =>
    (frame.sees ?? []).some(
      (s) => s.path.join('/') === key && (s.objects ?? []).some((o) => o.object === object),
    ),
  );
}
