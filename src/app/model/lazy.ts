/**
 * Parts of a model worked out when first read, then kept. A drag derives a lesson's whole
 * model every frame, but only the views in sight read their parts (a view out of sight waits,
 * an embed shows one view, and the plot keeps its window while a point is dragged): a part no
 * one reads costs nothing. A lazy part counts as present before it is computed (see `present`).
 */
export function lazy<T extends object, P extends object>(eager: T, parts: { [K in keyof P]: () => P[K] }): T & P {
  for (const key of Object.keys(parts) as (keyof P & string)[]) {
    Object.defineProperty(eager, key, { enumerable: true, configurable: true, get: once(parts[key]) });
  }
  return eager as T & P;
}

/** `compute`, run on the first call only; later calls return its first result. */
export function once<V>(compute: () => V): () => V {
  let computed: { value: V } | null = null;
  return () => (computed ??= { value: compute() }).value;
}

/** Whether `model` has a part `key`, without computing a lazy one. */
export function present<T extends object>(model: T, key: keyof T & string): boolean {
  const descriptor = Object.getOwnPropertyDescriptor(model, key);
  return descriptor?.get ? true : Boolean(descriptor?.value);
}
