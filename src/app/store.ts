/**
 * The one state of a lesson. Inputs call `set`; subscribers (the views) run once per
 * animation frame with the newest state, so every view updates in the same frame.
 */
export type Listener<S> = (state: S) => void;

export class Store<S> {
  private current: S;
  private readonly listeners = new Set<Listener<S>>();
  private frame = 0;

  constructor(initial: S) {
    this.current = initial;
  }

  get state(): S {
    return this.current;
  }

  set(next: S): void {
    this.current = next;
    if (this.frame === 0) {
      this.frame = requestAnimationFrame(() => {
        this.frame = 0;
        this.flush();
      });
    }
  }

  update(change: (state: S) => S): void {
    this.set(change(this.current));
  }

  /** Runs listeners now (first paint, tests of the pipeline). */
  flush(): void {
    for (const l of this.listeners) l(this.current);
  }

  subscribe(listener: Listener<S>): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  dispose(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.listeners.clear();
  }
}
