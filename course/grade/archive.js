// Reads a hand-in zip without trusting it. The central directory is parsed here (not by a
// library) because the checks need what libraries hide: the Unix file type (to keep only
// regular files, never symlinks), the declared sizes BEFORE anything is inflated (zip bombs),
// and the raw names (zip-slip). Entries are inflated by fflate into a buffer of exactly the
// declared size, so a lying size truncates instead of growing, and the CRC then rejects it.
// Nothing is written to disk: callers get bytes and choose their own file names.
import { inflateSync } from 'fflate';

export const LIMITS = {
  maxArchiveBytes: 32 * 1024 * 1024, // the zip file itself
  maxEntries: 200, // central directory records, directories included
  maxEntryBytes: 4 * 1024 * 1024, // one entry, uncompressed (a page is ~10 KB)
  maxTotalBytes: 16 * 1024 * 1024, // all entries, uncompressed
};

/** A reason to refuse the whole archive; `message` is what the grades row says. */
export class ArchiveError extends Error {}

const EOCD = 0x06054b50;
const CENTRAL = 0x02014b50;
const LOCAL = 0x04034b50;
const S_IFMT = 0o170000;
const S_IFREG = 0o100000;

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

/**
 * Why an entry name must never be used as a path, or null: `..` segments, absolute paths,
 * drive letters, NUL (zip-slip). Backslashes count as separators, as Windows tools write them.
 */
export function unsafeName(name) {
  if (name.includes('\0')) return 'contains a NUL byte';
  if (/^[\\/]/.test(name)) return 'is an absolute path';
  if (/^[a-zA-Z]:/.test(name)) return 'starts with a drive letter';
  if (name.split(/[\\/]/).includes('..')) return 'contains ".."';
  return null;
}

function findEndRecord(view) {
  // The end record is 22 bytes plus a comment of at most 65535 bytes, at the very end.
  for (let at = view.byteLength - 22; at >= Math.max(0, view.byteLength - 22 - 65535); at--) {
    if (view.getUint32(at, true) === EOCD) return at;
  }
  throw new ArchiveError('not a zip file (no end of central directory record)');
}

/**
 * Lists and checks the entries. Returns { entries: [{ name, method, compressedSize, size, crc,
 * offset }], skipped: [{ name, why }] }: only regular, unencrypted, stored or deflated files.
 * Throws ArchiveError for a corrupt directory, an unsafe name, or a size or count over LIMITS.
 */
export function listZip(bytes, limits = LIMITS) {
  if (bytes.length > limits.maxArchiveBytes) {
    throw new ArchiveError(`archive is ${bytes.length} bytes, more than the ${limits.maxArchiveBytes} allowed`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.byteLength < 22) throw new ArchiveError('not a zip file (too short)');
  const end = findEndRecord(view);
  const count = view.getUint16(end + 10, true);
  const dirSize = view.getUint32(end + 12, true);
  const dirOffset = view.getUint32(end + 16, true);
  if (count === 0xffff || dirOffset === 0xffffffff) throw new ArchiveError('ZIP64 archives are not accepted; zip the pages with an ordinary zip tool');
  if (count > limits.maxEntries) throw new ArchiveError(`archive has ${count} entries, more than the ${limits.maxEntries} allowed (zip bomb?)`);
  if (dirOffset + dirSize > end) throw new ArchiveError('corrupt zip (central directory out of bounds)');
  const entries = [];
  const skipped = [];
  let total = 0;
  let at = dirOffset;
  for (let i = 0; i < count; i++) {
    if (at + 46 > end || view.getUint32(at, true) !== CENTRAL) throw new ArchiveError('corrupt zip (bad central directory record)');
    const madeBy = view.getUint16(at + 4, true) >> 8;
    const flags = view.getUint16(at + 8, true);
    const method = view.getUint16(at + 10, true);
    const crc = view.getUint32(at + 16, true);
    const compressedSize = view.getUint32(at + 20, true);
    const size = view.getUint32(at + 24, true);
    const nameLength = view.getUint16(at + 28, true);
    const extraLength = view.getUint16(at + 30, true);
    const commentLength = view.getUint16(at + 32, true);
    const mode = view.getUint32(at + 38, true) >>> 16;
    const offset = view.getUint32(at + 42, true);
    const rawName = bytes.subarray(at + 46, at + 46 + nameLength);
    // Bit 11: UTF-8 names; older tools write CP437, which for ASCII names reads the same.
    const name = new TextDecoder(flags & 0x800 ? 'utf-8' : 'latin1').decode(rawName);
    at += 46 + nameLength + extraLength + commentLength;
    const unsafe = unsafeName(name);
    if (unsafe) throw new ArchiveError(`unsafe entry name ${JSON.stringify(name)}: it ${unsafe} (zip-slip); archive refused`);
    if (name.endsWith('/') || name.endsWith('\\')) continue;
    // Made on Unix (3): the high 16 bits hold st_mode, which tells symlinks and devices apart.
    if (madeBy === 3 && mode !== 0 && (mode & S_IFMT) !== S_IFREG) {
      skipped.push({ name, why: 'not a regular file (symlink or device)' });
      continue;
    }
    if (flags & 1) {
      skipped.push({ name, why: 'encrypted' });
      continue;
    }
    if (method !== 0 && method !== 8) {
      skipped.push({ name, why: `compression method ${method} (only stored and deflate are read)` });
      continue;
    }
    if (size > limits.maxEntryBytes) {
      throw new ArchiveError(`entry ${JSON.stringify(name)} unpacks to ${size} bytes, more than the ${limits.maxEntryBytes} allowed (zip bomb?)`);
    }
    total += size;
    if (total > limits.maxTotalBytes) {
      throw new ArchiveError(`entries unpack to more than the ${limits.maxTotalBytes} bytes allowed in total (zip bomb?)`);
    }
    entries.push({ name, method, compressedSize, size, crc, offset });
  }
  return { entries, skipped };
}

/** The bytes of one entry from listZip; throws ArchiveError if it is corrupt or lies about its size. */
export function readEntry(bytes, entry) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const { offset, compressedSize, size, name } = entry;
  if (offset + 30 > bytes.length || view.getUint32(offset, true) !== LOCAL) {
    throw new ArchiveError(`corrupt zip (no local header for ${JSON.stringify(name)})`);
  }
  const start = offset + 30 + view.getUint16(offset + 26, true) + view.getUint16(offset + 28, true);
  if (start + compressedSize > bytes.length) throw new ArchiveError(`corrupt zip (${JSON.stringify(name)} runs past the end)`);
  const raw = bytes.subarray(start, start + compressedSize);
  let data;
  try {
    data = entry.method === 0 ? raw.slice() : inflateSync(raw, { out: new Uint8Array(size) });
  } catch (err) {
    throw new ArchiveError(`corrupt zip (${JSON.stringify(name)}: ${err.message})`);
  }
  if (data.length !== size || crc32(data) !== entry.crc) {
    throw new ArchiveError(`corrupt zip (${JSON.stringify(name)} fails its CRC check or lies about its size)`);
  }
  return data;
}
