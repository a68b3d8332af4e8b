// The page's panels: the goals on the frame, its sight lines in words, the actions as bars under
// the timeline, and the search's sequences to step through (a plan's trace, version 2).

function element(tag, attributes = {}, text = '') {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (text) node.textContent = text;
  return node;
}

function round(values) {
  return `(${values.map((v) => v.toFixed(2)).join(', ')})`;
}

function ownerText(owner) {
  if (!owner) return 'something';
  return owner.part ? `${owner.name} ${owner.part}` : owner.name;
}

/** Each goal's status on the frame: pending, satisfied (green) or failed (red). */
export function renderGoals(list, frame) {
  list.replaceChildren();
  for (const goal of frame?.goals ?? []) {
    const item = element('li', { 'data-status': goal.status, class: `goal ${goal.status}` });
    item.append(element('span', { class: 'status' }, goal.status));
    item.append(element('span', { class: 'text' }, goal.goal));
    if (goal.frame >= 0) item.append(element('span', { class: 'when' }, ` decided on frame ${goal.frame}`));
    item.append(element('span', { class: 'now' }, goal.holds_now ? ' · holds now' : ''));
    list.append(item);
  }
}

/** The frame's sight lines in words: who looks at what, seen, or blocked by what and where. */
export function renderSightLines(list, lines, derived, root) {
  list.replaceChildren();
  for (const line of lines ?? []) {
    // An empty path is the root's own eyes.
    const who = line.path.length > 0 ? line.path.join(' → ') : root || 'the root';
    const target = line.target.part ? `${line.target.name} ${line.target.part}` : line.target.name;
    let text = `${who} → ${target}: `;
    if (line.visible) text += 'seen';
    else if (line.in_view === false) text += 'out of view';
    else if (line.blocked_at) text += `blocked by ${ownerText(line.blocker)} at ${round(line.blocked_at)}`;
    else text += 'not seen (out of view or too little of it visible)';
    if (typeof line.visible_fraction === 'number') {
      text += ` (${Math.round(line.visible_fraction * 100)}% of it visible${line.seen ? ', seen' : ', not seen'})`;
    }
    if (line.world && line.world.length > 0) text += ` [in ${line.world.join(' → ')}'s believed world]`;
    if (line.goal) text += ` — for “${line.goal}”`;
    list.append(element('li', { class: line.visible ? 'seen' : 'blocked' }, text));
  }
  if (derived && (lines ?? []).length > 0) {
    list.append(
      element('li', { class: 'note' }, 'lines derived by the page from what each agent sees (version 1 trace)'),
    );
  }
}

/** The actions as bars under the slider, each from its start frame to its end frame. */
export function renderActionBars(container, trace) {
  container.replaceChildren();
  const last = Math.max(trace.frames.length, 1);
  const first = trace.frames[0]?.frame ?? 1;
  for (const action of trace.actions) {
    const end = action.end_frame >= 0 ? action.end_frame : first + last - 1;
    const left = ((action.start_frame - first) / last) * 100;
    const width = Math.max(((end - action.start_frame) / last) * 100, 0.5);
    const params = Object.entries(action.params ?? {})
      .filter(([key]) => key !== 'seed')
      .map(([key, value]) => `${key}=${value}`)
      .join(' ');
    const bar = element('div', { class: `bar ${action.outcome}`, title: `${action.action} ${params}` });
    bar.style.left = `${left}%`;
    bar.style.width = `${width}%`;
    bar.textContent = action.action;
    container.append(bar);
  }
}

/** The search's tried sequences as a tree; `select(index)` shows one. */
export class SearchPanel {
  constructor(root, search, onSelect) {
    this.root = root;
    this.search = search;
    this.onSelect = onSelect;
    this.index = 0;
    if (!search || !Array.isArray(search.sequences) || search.sequences.length === 0) {
      root.hidden = true;
      return;
    }
    root.hidden = false;
    this.depths = new Map();
    for (const sequence of search.sequences) {
      const parent = this.depths.get(sequence.parent);
      this.depths.set(sequence.id, parent === undefined ? 0 : parent + 1);
    }
    const omitted = search.omitted > 0 ? ` (and ${search.omitted} more not recorded)` : '';
    root.querySelector('#search-strategy').textContent =
      `${search.strategy ?? 'search'}: ${search.sequences.length} sequences tried${omitted}`;
    const list = root.querySelector('#search-tree');
    list.replaceChildren();
    search.sequences.forEach((sequence, index) => {
      const last = sequence.actions?.[sequence.actions.length - 1];
      const label = last ? `${last.action} ${Object.entries(last.params ?? {})
        .filter(([key]) => key !== 'seed')
        .map(([k, v]) => `${k}=${v}`)
        .join(' ')}` : '(start)';
      const chosen = sequence.id === search.chosen;
      const item = element('li', { class: `sequence ${sequence.end}${chosen ? ' chosen' : ''}`, 'data-id': String(sequence.id) });
      item.style.paddingLeft = `${this.depths.get(sequence.id) * 0.8}em`;
      item.textContent = `#${sequence.id} ${label} — ${sequence.end}${chosen ? ' (the plan)' : ''}`;
      item.addEventListener('click', () => this.select(index));
      list.append(item);
    });
    root.querySelector('#search-prev').addEventListener('click', () => this.select(this.index - 1));
    root.querySelector('#search-next').addEventListener('click', () => this.select(this.index + 1));
    this.select(0);
  }

  select(index) {
    const sequences = this.search.sequences;
    this.index = Math.min(Math.max(index, 0), sequences.length - 1);
    const sequence = sequences[this.index];
    for (const item of this.root.querySelectorAll('#search-tree li')) {
      item.classList.toggle('selected', item.dataset.id === String(sequence.id));
    }
    const detail = this.root.querySelector('#search-detail');
    detail.replaceChildren();
    detail.append(element('div', { id: 'search-position' }, `sequence ${this.index + 1} of ${sequences.length} (#${sequence.id})`));
    const steps = element('ol');
    for (const action of sequence.actions ?? []) {
      const params = Object.entries(action.params ?? {})
        .map(([k, v]) => `${k}=${v}`)
        .join(' ');
      steps.append(element('li', {}, `${action.action} ${params}`));
    }
    detail.append(steps);
    let ending = `ended: ${sequence.end}`;
    if (sequence.goal) ending += ` — “${sequence.goal}”`;
    if (sequence.frame !== undefined && sequence.frame !== null && sequence.frame >= 0) ending += ` on frame ${sequence.frame}`;
    detail.append(element('div', { id: 'search-end', 'data-end': sequence.end }, ending));
    if (this.onSelect) this.onSelect(sequence);
  }
}
