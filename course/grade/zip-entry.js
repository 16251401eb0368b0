// One entry of a hand-in zip as Info-ZIP unzip would extract it, judged from its central
// directory record alone (yauzl's Entry, read with decodeStrings: false): its name decoded, whether
// it is a file, a directory or something to skip, whether that name may be used as a path at all
// (zip-slip), and whether it is macOS Finder's metadata rather than the student's. Nothing of the
// archive is read here; the listing that refuses or skips on these answers is the archive's.
import yauzl from 'yauzl';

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
