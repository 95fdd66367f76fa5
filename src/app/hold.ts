/**
 * Boxes that keep their size while a point is dragged: each panel, each box directly in it
 * and each formula block. A held box has a fixed height and `contain: strict` (the `.held`
 * class), so Blink lays out a box whose content changed on its own, and nothing below it jumps
 * while the point moves.
 *
 * The boxes inside matter most. Blink never starts a layout at a grid item, so a changed number
 * anywhere in a panel laid out the lesson's grid from the document down: two thirds of a
 * lone-curve drag's layout. A box inside a panel can be laid out on its own, and a formula
 * block held by itself re-lays out one formula, not its neighbours.
 *
 * A held box is asked each frame whether its content grew past it, but only when something in
 * it changed since the last frame (a mutation observer says which): each ask is a layout
 * query, about 3 µs, and a B-spline drag holds 40 boxes, most of which a move leaves as they are.
 */
export interface SizeHold {
  /** Holds the panels and the boxes in them at their current heights; a held box only grows to fit what it holds. */
  hold(panels: readonly HTMLElement[]): void;
  /** Lets every box size itself to its content again. */
  release(): void;
}

/** The boxes held with their panel: those directly in it, and the formula blocks (tex.ts). */
const HELD_INSIDE = ':scope > *, .tex';

/** What may make a box's content grow: new nodes, new text, a node shown or hidden or restyled by class. */
const CHANGES: MutationObserverInit = { childList: true, characterData: true, subtree: true, attributes: true, attributeFilter: ['hidden', 'class'] };

/** Displays whose width comes from the box around them, not from what they hold. */
const FILLS_WIDTH = new Set(['block', 'flow-root', 'flex', 'grid', 'list-item', 'table-caption']);
const flows = (display: string) => display === 'block' || display === 'flow-root' || display === 'list-item';

/**
 * Which boxes may be held. Held, a box is sized as if empty but for the height it is given, so
 * only a block that takes its width from a block around it keeps its size (a button or a flex
 * item would shrink to nothing). A box not drawn is left out (held at 0 px it would be clipped
 * once shown), and so is one out of the flow: it moves nothing.
 */
function holdable(box: Element): box is HTMLElement {
  if (!(box instanceof HTMLElement) || box.offsetHeight === 0) return false;
  const style = getComputedStyle(box);
  const around = box.parentElement ? getComputedStyle(box.parentElement).display : '';
  return FILLS_WIDTH.has(style.display) && flows(around) && style.position !== 'absolute' && style.position !== 'fixed' && style.float === 'none';
}

interface HeldBox {
  box: HTMLElement;
  /** The height it is held at. */
  height: number;
  /** Its scrollHeight when its content fits: clientHeight, plus what reached past it when it was held (a label's overhang, say), which is not growth. */
  fits: number;
}

export function createSizeHold(): SizeHold {
  /** Each held panel, with the boxes held in it, innermost first and the panel last. */
  const held = new Map<HTMLElement, HeldBox[]>();
  /** Each held box by its element, to find the one a change happened in. */
  const byBox = new Map<Element, HeldBox>();
  /** Held boxes with a change in them since the last frame. */
  const changed = new Set<HeldBox>();
  const note = (records: readonly MutationRecord[]) => {
    for (const { type, target } of records) {
      const at = target instanceof Element ? target : target.parentElement;
      // A face's text changes in a box of fixed size (live-numbers.ts): nothing around it moves.
      if (!at || (type === 'characterData' && at.closest('.live-face'))) continue;
      const box = byBox.get(at.closest('.held') ?? at);
      if (box) changed.add(box);
    }
  };
  const changes = new MutationObserver(note);
  return {
    hold(panels) {
      // Called at the start of a frame, before any view writes: layout is clean, so these
      // reads cost nothing. All reads come before the first write, and a box already held
      // costs one read in a frame after a change in it.
      const fresh = panels.filter((panel) => !held.has(panel)).map((panel) => {
        const inside = [...panel.querySelectorAll(HELD_INSIDE)].filter(holdable).reverse();
        // The exact height, not offsetHeight's whole pixels (a box rounded down or up moves what
        // follows it), and in the box's own pixels, not the screen's: the presentation scales its stage.
        return [panel, [...inside, panel].map((box) => ({ box, height: parseFloat(getComputedStyle(box).height), fits: box.scrollHeight }))] as const;
      });
      note(changes.takeRecords());
      const growth = [...held.values()].map((boxes) => boxes.map((held) => [held, changed.has(held) ? held.box.scrollHeight - held.fits : 0] as const));
      changed.clear();
      for (const [panel, boxes] of fresh) {
        for (const { box, height } of boxes) {
          box.style.height = `${height}px`;
          box.classList.add('held');
        }
        held.set(panel, boxes);
        for (const box of boxes) byBox.set(box.box, box);
        changes.observe(panel, CHANGES);
      }
      // The classes just added are no change of content.
      changes.takeRecords();
      // Content that grew past its box (a whole number turned into a fraction) is clipped for
      // one frame at most: the box grows by the overflow, and every held box around it with it.
      for (const boxes of growth) {
        const grown = new Map<Element, number>();
        // Innermost first, so a box's growth has reached the box around it before that one is sized.
        for (const [held, own] of boxes) {
          const extra = own + (grown.get(held.box) ?? 0);
          if (extra <= 0) continue;
          held.height += extra;
          held.fits += extra;
          held.box.style.height = `${held.height}px`;
          const around = held.box.parentElement?.closest('.held');
          if (around) grown.set(around, (grown.get(around) ?? 0) + extra);
        }
      }
    },
    release() {
      changes.disconnect();
      changed.clear();
      byBox.clear();
      for (const boxes of held.values()) {
        for (const { box } of boxes) {
          box.classList.remove('held');
          box.style.removeProperty('height');
        }
      }
      held.clear();
    },
  };
}
