/**
 * The one state of a lesson. Inputs call `set`; subscribers (the views) run once per
 * animation frame with the newest state, so every view updates in the same frame. A state
 * equal to the current one is no change: nothing is drawn again.
 */
export type Listener<S> = (state: S) => void;

export class Store<S> {
  private current: S;
  private readonly listeners = new Set<Listener<S>>();
  private frame = 0;

  constructor(
    initial: S,
    private readonly equal: (a: S, b: S) => boolean = Object.is,
  ) {
    this.current = initial;
  }

  get state(): S {
    return this.current;
  }

  set(next: S): void {
    if (this.equal(next, this.current)) return;
    this.current = next;
    if (this.frame === 0) {
      this.frame = requestAnimationFrame(() => {
        this.frame = 0;
        this.flush();
      });
    }
  }

  /**
   * Sets the state and draws it in this task. For input the browser already delivers once per
   * frame (pointer moves, an animation's frame callback): waiting for another frame callback
   * would only add one, and it costs a drag a fifth of a millisecond per move here.
   */
  setNow(next: S): void {
    if (this.equal(next, this.current)) return;
    this.current = next;
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.flush();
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
