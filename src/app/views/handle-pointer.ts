/**
 * Pointer input for a plot's draggable handles, shared by the curve view and the exercise
 * figure. A press on a handle drags it (the plot holds the pointer); a press that does not move
 * selects it instead, and a click elsewhere on the plot then moves the selected handle there:
 * the single-pointer alternative to dragging. Both report where the pointer is in the plot's
 * view-box units (null while the plot is not laid out).
 */
import { clientToViewBox, viewBoxPoint } from './frame';

export type ViewBoxPoint = [number, number] | null;

export interface HandlePointerActions {
  /** The pointer moved to `at` while `id` is pressed. */
  drag(id: string, at: ViewBoxPoint, e: PointerEvent): void;
  /** The plot was clicked at `at` with `id` selected: move the handle there. */
  place(id: string, at: ViewBoxPoint): void;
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
  /**
   * The plot's client → view-box map, read at a drag's first move and kept until it ends. Read
   * in every move, it brought the page up to date first: 44 µs, against 7 for a second read in
   * the same move. A held drag keeps the page's sizes (app/hold.ts), so only a scroll or a
   * resize moves the plot meanwhile, and either drops the map.
   */
  let dragMap: DOMMatrixReadOnly | null = null;
  const forgetMap = () => (dragMap = null);
  const pointAt = (map: DOMMatrixReadOnly | null, e: MouseEvent): ViewBoxPoint => (map ? viewBoxPoint(map, e) : null);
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
    forgetMap();
    window.addEventListener('scroll', forgetMap, { capture: true, passive: true });
    window.addEventListener('resize', forgetMap);
  });
  plot.addEventListener('pointermove', (e) => {
    if (!dragging || e.pointerId !== dragging.pointer) return;
    dragging.moved = true;
    dragMap ??= clientToViewBox(plot);
    actions.drag(dragging.id, pointAt(dragMap, e), e);
  });
  const endDrag = (e: PointerEvent) => {
    if (!dragging || e.pointerId !== dragging.pointer) return;
    pressEndedOnHandle = e.type === 'pointerup';
    select(dragging.moved || selected === dragging.id ? null : dragging.id);
    dragging = null;
    host.classList.remove('dragging');
    window.removeEventListener('scroll', forgetMap, { capture: true });
    window.removeEventListener('resize', forgetMap);
    forgetMap();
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
    actions.place(selected, pointAt(clientToViewBox(plot), e));
    select(null);
  });
  return { isDragging: () => dragging !== null, selected: () => selected, select };
}
