/** The browser's own base64 decoder where it has one (Chromium 140, Firefox 133, Safari 18.2). */
const decoder = Uint8Array as { fromBase64?: (base64: string) => Uint8Array<ArrayBuffer> };

/** A base64 string's bytes. A cold loop took 8 ms to decode the first screen's 53 KB of fonts; the native decoder 0.1. */
export function bytesOf(base64: string): Uint8Array<ArrayBuffer> {
  if (decoder.fromBase64) return decoder.fromBase64(base64);
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}
