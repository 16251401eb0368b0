#!/usr/bin/env node
// `npm start`: serves the repo root so the lesson pages can load their modules, textures and
// models (browsers refuse ES modules and textures from file:// URLs).
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../infra/static-server.js';
import { PAGES } from '../lesson/pages.js';

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const DEFAULT_PORT = 8000;

function usageError(message) {
  console.error(`serve: ${message}`);
  console.error('usage: npm start [-- --port N]   (or PORT=N npm start)');
  process.exit(2);
}

// --port N / --port=N wins over PORT so a one-off override needs no env change.
export function parsePort(argv, env) {
  let raw = env.PORT;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--port') raw = argv[++i];
    else if (arg.startsWith('--port=')) raw = arg.slice('--port='.length);
    else if (arg === '--help' || arg === '-h') return null;
    else throw new Error(`unknown argument ${arg}`);
  }
  if (raw === undefined || raw === '') return DEFAULT_PORT;
  const port = Number(raw);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    throw new Error(`port must be an integer 0-65535, got ${JSON.stringify(raw)}`);
  }
  return port;
}

async function main() {
  let port;
  try {
    port = parsePort(process.argv.slice(2), process.env);
  } catch (err) {
    usageError(err.message);
  }
  if (port === null) {
    console.log('usage: npm start [-- --port N]   (or PORT=N npm start)');
    return;
  }
  let server;
  try {
    server = await startServer({ root: REPO_ROOT, port });
  } catch (err) {
    if (err.code === 'EADDRINUSE') {
      console.error(`serve: port ${port} is already in use (another server running?).`);
      console.error('Stop it, or pick another port: PORT=8001 npm start   or   npm start -- --port 8001');
      process.exit(2);
    }
    console.error(`serve: could not start the server on port ${port}: ${err.message}`);
    process.exit(1);
  }
  // Print localhost, not 127.0.0.1: it is the address students type and the one the lessons mention.
  const base = `http://localhost:${server.port}`;
  console.log(`Shader lab: open ${base}/${PAGES[0]}`);
  for (const page of PAGES.slice(1)) console.log(`            or   ${base}/${page}`);
  console.log(`Serving ${REPO_ROOT} (no caching: reload to see edits). Ctrl+C to stop.`);

  const stop = () => server.close().then(() => process.exit(0));
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main();
}
