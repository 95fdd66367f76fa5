/**
 * A small seeded generator (mulberry32) for exercise variants: the same seed gives the same
 * numbers on every machine, so an instructor can hand a whole class one variant by its seed.
 * Only small integers and halves come out, so the answers stay readable.
 */
export class Random {
  private state: number;

  constructor(seed: number) {
    // Spread nearby seeds apart: seeds 1, 2, 3 should not start alike.
    this.state = (Math.imul(seed ^ 0x5bd1e995, 0x9e3779b1) >>> 0) || 0x6d2b79f5;
  }

  /** Uniform in [0, 1). */
  next(): number {
    let t = (this.state = (this.state + 0x6d2b79f5) >>> 0);
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  }

  /** A whole number from lo to hi, both included. */
  int(lo: number, hi: number): number {
    return lo + Math.floor(this.next() * (hi - lo + 1));
  }

  /** A whole number from lo to hi other than 0. */
  nonZero(lo: number, hi: number): number {
    for (;;) {
      const n = this.int(lo, hi);
      if (n !== 0) return n;
    }
  }

  pick<T>(items: readonly T[]): T {
    return items[this.int(0, items.length - 1)]!;
  }

  /** A 2D point with whole coordinates in [lo, hi]. */
  point(lo: number, hi: number): number[] {
    return [this.int(lo, hi), this.int(lo, hi)];
  }

  /** `count` different whole numbers from lo to hi, in increasing order. */
  distinct(count: number, lo: number, hi: number): number[] {
    const chosen = new Set<number>();
    while (chosen.size < count) chosen.add(this.int(lo, hi));
    return [...chosen].sort((a, b) => a - b);
  }
}
