/**
 * Pointer input for a plot's draggable handles, shared by the curve view and the exercise
 * figure. A press on a handle drags it (the plot holds the pointer); a press that does not move
 * selects it instead, and a click elsewhere on the plot then moves the selected handle there:
 * the single-pointer alternative to dragging.
 */
export interface HandlePointerActions {
  /** The pointer moved while `id` is pressed. */
  drag(id: string, e: PointerEvent): void;
  /** The plot was clicked with `id` selected: move it to where the click landed. */
  place(id: string, e: MouseEvent): void;
  /** The selection changed (mark the handles). */
  selected(id: string | null): void;
  /** A drag or press ended. */
  ended?(): void;
}

export interface HandlePointer {
  /** Whether a handle is being dragged (the plot's frame stays put meanwhile). */
  isDragging(): boolean;
  selected(): string | null;
  select(id: string | null): void;
}

/** Wires `plot` for dragging its `.handle[data-id]` elements; `host` carries the class `dragging` meanwhile. */
export function handlePointer(plot: SVGSVGElement, host: Element, actions: HandlePointerActions): HandlePointer {
  let dragging: { id: string; pointer: number; moved: boolean } | null = null;
  let selected: string | null = null;
  const select = (id: string | null) => {
    selected = id;
    actions.selected(id);
  };
  // The click that ends a press on a handle lands on the plot (it holds the pointer capture):
  // it must not count as the second click of the single-pointer move.
  let pressEndedOnHandle = false;
  plot.addEventListener('pointerdown', (e) => {
    pressEndedOnHandle = false;
    const target = (e.target as Element).closest<SVGGElement>('.handle');
    if (!target) return;
    e.preventDefault();
    target.focus();
    plot.setPointerCapture(e.pointerId);
    dragging = { id: target.dataset.id!, pointer: e.pointerId, moved: false };
    host.classList.add('dragging');
  });
  plot.addEventListener('pointermove', (e) => {
    if (!dragging || e.pointerId !== dragging.pointer) return;
    dragging.moved = true;
    actions.drag(dragging.id, e);
  });
  const endDrag = (e: PointerEvent) => {
    if (!dragging || e.pointerId !== dragging.pointer) return;
    pressEndedOnHandle = e.type === 'pointerup';
    select(dragging.moved || selected === dragging.id ? null : dragging.id);
    dragging = null;
    host.classList.remove('dragging');
    if (plot.hasPointerCapture(e.pointerId)) plot.releasePointerCapture(e.pointerId);
    actions.ended?.();
  };
  plot.addEventListener('pointerup', endDrag);
  plot.addEventListener('pointercancel', endDrag);
  plot.addEventListener('click', (e) => {
    if (pressEndedOnHandle) {
      pressEndedOnHandle = false;
      return;
    }
    if ((e.target as Element).closest('.handle') || !selected) return;
    actions.place(selected, e);
    select(null);
  });
  return { isDragging: () => dragging !== null, selected: () => selected, select };
}
