// How the research page hands bytes to Node: page.evaluate passes strings cheaply and arrays of
// numbers slowly, so float buffers and texels leave the page as base64 of their bytes.

/** Base64 of `bytes` (a Uint8Array). */
export function toBase64(bytes) {
  let text = '';
  const CHUNK = 0x8000; // String.fromCharCode takes its arguments on the stack
  for (let i = 0; i < bytes.length; i += CHUNK) text += String.fromCharCode.apply(null, bytes.subarray(i, i + CHUNK));
  return btoa(text);
}
