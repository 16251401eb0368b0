// Reads a hand-in zip without trusting it, through yauzl (its README): it reads
// the central directory (zip64 too) and gives each entry's externalFileAttributes and
// uncompressedSize before anything is inflated, the raw name bytes (decodeStrings: false), and it
// enforces the declared size while inflating (validateEntrySizes). What yauzl leaves to its
// caller is done here: the file type decided as Info-ZIP unzip decides it, the zip-slip and zip
// bomb limits, and the CRC check ("No CRC-32 Checking" in yauzl's README).
// Nothing is written to disk: callers get bytes and choose their own file names.
import yauzl from 'yauzl';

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

/**
 * Why an entry name must never be used as a path, or null: `..` segments, absolute paths,
 * drive letters, NUL (zip-slip). Backslashes count as separators whoever wrote the zip.
 */
export function unsafeName(name) {
  if (name.includes('\0')) return 'contains a NUL byte';
  if (/^[\\/]/.test(name)) return 'is an absolute path';
  if (/^[a-zA-Z]:/.test(name)) return 'starts with a drive letter';
  if (name.split(/[\\/]/).includes('..')) return 'contains ".."';
  return null;
}

// "Version made by" host numbers (APPNOTE.TXT 4.4.2.2, unzip's unzpriv.h). unzip's mapattr()
// (unix/unix.c) reads the high 16 bits as a Unix st_mode for these hosts.
const UNIX_MODE_HOSTS = new Set([2, 3, 5, 12, 13, 16, 17, 18, 30]); // VMS, Unix, Atari, QDOS, Acorn, BeOS, Tandem, Theos, AtheOS
const MSDOS = 0;
// Names from DOS, OS/2 and NTFS are in the OEM code page (CP437); unzip leaves other hosts'
// names as the bytes they are, which on today's systems is UTF-8 (unzpriv.h, _OEM_INTERN).
const OEM_HOSTS = new Set([0, 6, 11]);
const S_IFMT = 0o170000;
const S_IFREG = 0o100000;
const S_IFDIR = 0o040000;
const DOS_DIRECTORY = 0x10;
const OTHER_TYPES = {
  [0o010000]: 'a fifo',
  [0o020000]: 'a character device',
  [0o060000]: 'a block device',
  [0o120000]: 'a symbolic link',
  [0o140000]: 'a socket',
};

/** The entry's name as unzip would extract it: decoded, and DOS backslashes made separators. */
export function entryName({ versionMadeBy, generalPurposeBitFlag, fileNameRaw, extraFields }) {
  const host = versionMadeBy >> 8;
  let utf8 = false;
  if (!OEM_HOSTS.has(host)) {
    try {
      new TextDecoder('utf-8', { fatal: true }).decode(fileNameRaw);
      utf8 = true;
    } catch {
      /* not UTF-8: CP437 as the spec says */
    }
  }
  // Bit 11 or a valid Info-ZIP Unicode Path field (0x7075) win; strict: backslashes kept.
  const name = yauzl.getFileNameLowLevel(generalPurposeBitFlag | (utf8 ? 0x800 : 0), fileNameRaw, extraFields, true);
  // unzip (extract.c) turns backslashes into "/" in names made on MS-DOS that have no "/".
  return host === MSDOS && !name.includes('/') ? name.replaceAll('\\', '/') : name;
}

/** The st_mode unzip's mapattr() believes, or 0 when it believes none. */
function unixMode(host, dos, high, name) {
  if (UNIX_MODE_HOSTS.has(host)) return high;
  if (host !== MSDOS) return 0; // NTFS, HPFS, macOS (19), ...: the DOS attributes only
  // PKZip for Unix marks entries MS-DOS yet stores a mode: kept when its owner bits agree with
  // the DOS read-only and directory bits.
  const dir = dos & DOS_DIRECTORY || name.endsWith('/') ? 1 : 0;
  return (high & 0o700) === (0o400 | (((dos & 1 ? 0 : 2) | dir) << 6)) ? high : 0;
}

/**
 * What unzip would make of an entry: { kind: 'file' | 'directory' } or { kind: 'skip', why }.
 * The type bits of the mode decide when there are any (0, as Python's writestr leaves them,
 * means none); a link, device, fifo or socket is skipped even if its name ends in "/", as unzip
 * treats a link so. Otherwise a trailing "/" or the DOS attribute 0x10 makes a directory.
 */
export function entryKind({ versionMadeBy, externalFileAttributes }, name) {
  const dos = externalFileAttributes & 0xff;
  const type = unixMode(versionMadeBy >> 8, dos, externalFileAttributes >>> 16, name) & S_IFMT;
  // unzip writes the odd types out as plain files (a link's target as its text), but none of
  // them is a student's page, and a device or fifo must never be opened.
  if (type !== 0 && type !== S_IFREG && type !== S_IFDIR) {
    return { kind: 'skip', why: `${OTHER_TYPES[type] ?? `file type ${type.toString(8)}`}, not a regular file` };
  }
  if (type === S_IFDIR || name.endsWith('/') || (type === 0 && dos & DOS_DIRECTORY)) return { kind: 'directory' };
  return { kind: 'file' };
}

/** Files macOS Finder and Archive Utility add to a zip, never the student's: not counted. */
export function isFinderMetadata(name) {
  const parts = name.split(/[\\/]/);
  const base = parts.at(-1);
  return parts.slice(0, -1).includes('__MACOSX') || base.startsWith('._') || base === '.DS_Store';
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
