// A small static server for the viewer: dist/ at /, the plan file at /plan.json (read on every
// request, so a plan written again shows on reload), and at /mesh?robot=R&uri=U the mesh file
// the plan's robot R lists for the URI U in its mesh_files (no other file is served). Loopback
// only: the viewer is a local tool, nothing here is meant to be reachable from other hosts.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, sep } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.png': 'image/png',
};

// Starts serving; resolves to { server, url } once listening. port 0 picks a free port.
// planPath may be null (the page then reports that plan.json is missing).
export function startServer({ distDir, planPath, port = 0, host = '127.0.0.1' }) {
  const root = normalize(distDir + sep);
  const server = createServer(async (req, res) => {
    const send = (code, type, body) => {
      res.writeHead(code, { 'Content-Type': type, 'Cache-Control': 'no-store' });
      res.end(body);
    };
    try {
      const path = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
      if (path === '/plan.json') {
        if (!planPath) return send(404, 'text/plain', 'no plan file given');
        try {
          return send(200, TYPES['.json'], await readFile(planPath));
        } catch (e) {
          return send(404, 'text/plain', `cannot read ${planPath}: ${e.code || e.message}`);
        }
      }
      if (path === '/mesh') {
        if (!planPath) return send(404, 'text/plain', 'no plan file given');
        const q = new URL(req.url, 'http://localhost').searchParams;
        let plan;
        try {
          plan = JSON.parse(await readFile(planPath, 'utf8'));
        } catch (e) {
          return send(404, 'text/plain', `cannot read ${planPath}: ${e.code || e.message}`);
        }
        const robot = (plan.robots ?? []).find((r) => r && r.name === q.get('robot'));
        const file = robot && robot.mesh_files && robot.mesh_files[q.get('uri')];
        if (typeof file !== 'string') return send(404, 'text/plain', 'no such mesh in the plan');
        const body = await readFile(file).catch(() => null);
        if (body === null) return send(404, 'text/plain', `cannot read ${file}`);
        return send(200, 'application/octet-stream', body);
      }
      const file = normalize(join(root, path === '/' ? 'index.html' : path));
      // No path outside dist/ (a "/../" request).
      if (!file.startsWith(root)) return send(403, 'text/plain', 'forbidden');
      const body = await readFile(file).catch(() => null);
      if (body === null) return send(404, 'text/plain', `not found: ${path}`);
      return send(200, TYPES[extname(file)] || 'application/octet-stream', body);
    } catch (e) {
      return send(500, 'text/plain', String(e.message || e));
    }
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      const { port: p } = server.address();
      resolve({ server, url: `http://${host}:${p}/` });
    });
  });
}
