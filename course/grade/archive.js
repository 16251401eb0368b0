// Reads a hand-in zip without trusting it, through yauzl (its README): it reads
// the central directory (zip64 too) and gives each entry's externalFileAttributes and
// uncompressedSize before anything is inflated, the raw name bytes (decodeStrings: false), and it
// enforces the declared size while inflating (validateEntrySizes). What yauzl leaves to its
// caller is done here: each entry's name and type read as Info-ZIP unzip reads them (entryName,
// entryKind) and an unsafe name refused (zip-slip), the zip bomb limits, and the CRC check
// ("No CRC-32 Checking" in yauzl's README).
// Nothing is written to disk: callers get bytes and choose their own file names.
import yauzl from 'yauzl';
import { entryKind, entryName, isFinderMetadata, unsafeName } from './zip-entry.js';

export const LIMITS = {
  maxArchiveBytes: 32 * 1024 * 1024, // the zip file itself
  maxEntries: 200, // central directory records, directories included
  maxEntryBytes: 4 * 1024 * 1024, // one entry, uncompressed (a page is ~10 KB)
  maxTotalBytes: 16 * 1024 * 1024, // all entries, uncompressed
};

/**
 * A reason to refuse the whole archive; `message` is what the grades row says, `limit` whether
 * it was a size or count over the limits given (a bigger archive, such as a course platform's
 * download of every hand-in, may still be read under limits of its own).
 */
export class ArchiveError extends Error {
  constructor(message, { limit = false } = {}) {
    super(message);
    this.limit = limit;
  }
}

const EOCD = 0x06054b50;
const LOCAL = 0x04034b50;

const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

export function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** True when the bytes start like a zip (a local header, or the end record of an empty zip). */
export function looksLikeZip(bytes) {
  if (bytes.length < 4) return false;
  const sig = bytes[0] | (bytes[1] << 8) | (bytes[2] << 16) | (bytes[3] << 24);
  return sig === LOCAL || sig === EOCD;
}

const refuse = (message) => new ArchiveError(message);
const overLimit = (message) => new ArchiveError(message, { limit: true });
// yauzl's own check, as a second opinion; it calls every backslash invalid, so it sees "/" instead.
const yauzlUnsafe = (name) => {
  const why = yauzl.validateFileName(name.replaceAll('\\', '/'));
  return why && `is refused by yauzl (${why})`;
};

/**
 * Lists and checks the entries. Resolves { entries: [{ name, method, compressedSize, size, crc }],
 * skipped: [{ name, why }], ignored: [name] }: entries are regular, unencrypted, stored or deflated
 * files; `ignored` the Finder metadata among them (left out of `entries`).
 * Rejects with ArchiveError for a corrupt zip, an unsafe name, or a size or count over LIMITS.
 */
export async function listZip(bytes, limits = LIMITS) {
  if (bytes.length > limits.maxArchiveBytes) {
    throw overLimit(`archive is ${bytes.length} bytes, more than the ${limits.maxArchiveBytes} allowed`);
  }
  let zipfile;
  try {
    const buffer = Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    zipfile = await yauzl.fromBufferPromise(buffer, { decodeStrings: false, validateEntrySizes: true, strictFileNames: true });
  } catch (err) {
    if (/signature not found/.test(err.message)) throw refuse('not a zip file (no end of central directory record)');
    throw refuse(`corrupt zip (${err.message})`);
  }
  const count = zipfile.entryCount;
  if (count > limits.maxEntries) throw overLimit(`archive has ${count} entries, more than the ${limits.maxEntries} allowed (zip bomb?)`);
  const entries = [];
  const skipped = [];
  const ignored = [];
  let total = 0;
  try {
    for await (const raw of zipfile.eachEntry()) {
      const name = entryName(raw);
      const unsafe = unsafeName(name) ?? yauzlUnsafe(name);
      if (unsafe) throw refuse(`unsafe entry name ${JSON.stringify(name)}: it ${unsafe} (zip-slip); archive refused`);
      const { kind, why } = entryKind(raw, name);
      if (kind === 'directory') continue;
      if (kind === 'skip') {
        skipped.push({ name, why });
        continue;
      }
      if (raw.isEncrypted()) {
        skipped.push({ name, why: 'encrypted' });
        continue;
      }
      if (!raw.canDecodeFileData()) {
        skipped.push({ name, why: `compression method ${raw.compressionMethod} (only stored and deflate are read)` });
        continue;
      }
      const size = raw.uncompressedSize;
      if (size > limits.maxEntryBytes) {
        throw overLimit(
          `entry ${JSON.stringify(name)} unpacks to ${size} bytes, more than the ${limits.maxEntryBytes} allowed (zip bomb?)`,
        );
      }
      total += size;
      if (total > limits.maxTotalBytes)
        throw overLimit(`entries unpack to more than the ${limits.maxTotalBytes} bytes allowed in total (zip bomb?)`);
      if (isFinderMetadata(name)) {
        ignored.push(name);
        continue;
      }
      const entry = { name, method: raw.compressionMethod, compressedSize: raw.compressedSize, size, crc: raw.crc32 };
      // The yauzl handles stay out of sight (not enumerable), so entries compare and print plainly.
      Object.defineProperties(entry, { zipfile: { value: zipfile }, raw: { value: raw } });
      entries.push(entry);
    }
  } catch (err) {
    if (err instanceof ArchiveError) throw err;
    throw refuse(`corrupt zip (${err.message})`);
  }
  return { entries, skipped, ignored };
}

/**
 * The bytes of one entry from listZip. The output buffer is exactly the declared size and yauzl
 * stops a stream that runs past it, so a lying entry never grows; the CRC is then checked.
 * Rejects with ArchiveError if the entry is corrupt or lies about its size.
 */
export async function readEntry(entry) {
  const { name, size, zipfile, raw } = entry;
  const lied = () => refuse(`corrupt zip (${JSON.stringify(name)} fails its CRC check or lies about its size)`);
  const data = new Uint8Array(size);
  let at = 0;
  try {
    const stream = await zipfile.openReadStreamPromise(raw);
    for await (const chunk of stream) {
      if (at + chunk.length > size) throw lied(); // leaving the loop destroys the stream
      data.set(chunk, at);
      at += chunk.length;
    }
  } catch (err) {
    if (err instanceof ArchiveError) throw err;
    if (/bytes in the stream/.test(err.message)) throw lied();
    throw refuse(`corrupt zip (${JSON.stringify(name)}: ${err.message})`);
  }
  if (at !== size || crc32(data) !== entry.crc) throw lied();
  return data;
}
