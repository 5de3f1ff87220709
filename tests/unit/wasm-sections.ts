// Reads a .wasm file's `target_features` custom section: the features LLVM compiled it with
// (the tool-conventions format: a count, then per feature a prefix byte '+' or '-' and a name).

function leb(bytes: Uint8Array, at: number): [value: number, next: number] {
  let value = 0;
  let shift = 0;
  for (;;) {
    const b = bytes[at++];
    value += (b & 0x7f) * 2 ** shift;
    shift += 7;
    if ((b & 0x80) === 0) return [value, at];
  }
}

export function targetFeatures(bytes: Uint8Array): string[] {
  const text = new TextDecoder();
  let at = 8; // magic and version
  while (at < bytes.length) {
    const id = bytes[at];
    const [size, body] = leb(bytes, at + 1);
    if (id === 0) {
      const [nameLen, nameAt] = leb(bytes, body);
      if (text.decode(bytes.subarray(nameAt, nameAt + nameLen)) === 'target_features') {
        let [count, p] = leb(bytes, nameAt + nameLen);
        const features: string[] = [];
        while (count-- > 0) {
          const prefix = String.fromCharCode(bytes[p]);
          const [len, s] = leb(bytes, p + 1);
          if (prefix === '+') features.push(text.decode(bytes.subarray(s, s + len)));
          p = s + len;
        }
        return features;
      }
    }
    at = body + size;
  }
  return [];
}
