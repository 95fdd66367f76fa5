/**
 * Panels that keep their size while a point is dragged. A held panel has a fixed height and
 * `contain: strict` (the `.held` class), so Blink lays out a panel whose numbers changed on its
 * own: without it, every frame laid out the whole page from the document down, and the
 * panel's resize observers ran. Nothing below a panel jumps while the point moves either.
 */
export interface SizeHold {
  /** Holds the panels at their current heights; a held set only grows to fit what it holds. */
  hold(panels: readonly HTMLElement[]): void;
  /** Lets every panel size itself to its content again. */
  release(): void;
}

export function createSizeHold(): SizeHold {
  const held = new Set<HTMLElement>();
  return {
    hold(panels) {
      // Called at the start of a frame, before any view writes: layout is clean, so these
      // reads cost nothing. All reads come before the first write.
      const fresh = panels.filter((panel) => !held.has(panel));
      const heights = fresh.map((panel) => panel.offsetHeight);
      // Content that grew past its box (a whole number turned into a fraction) is clipped for
      // one frame at most: the box grows by the overflow.
      const growth = [...held].map((panel) => [panel, panel.offsetHeight, panel.scrollHeight - panel.clientHeight] as const);
      fresh.forEach((panel, i) => {
        panel.style.height = `${heights[i]}px`;
        panel.classList.add('held');
        held.add(panel);
      });
      for (const [panel, height, overflow] of growth) {
        if (overflow > 0) panel.style.height = `${height + overflow}px`;
      }
    },
    release() {
      for (const panel of held) {
        panel.classList.remove('held');
        panel.style.removeProperty('height');
      }
      held.clear();
    },
  };
}
