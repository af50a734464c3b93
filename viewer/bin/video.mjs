// Videos of a plan's motion for mcsp-view --gif/--mp4: frames shot by the page (PNG files in a
// temporary directory) put together by ffmpeg, Debian's package (found on PATH or given).
import { spawn } from 'node:child_process';
import { accessSync, constants, statSync } from 'node:fs';
import { delimiter, join } from 'node:path';

export class FfmpegMissing extends Error {}

// The ffmpeg to use: an explicit path, else the first on PATH. Throws FfmpegMissing naming the
// package when there is none.
export function ffmpegPath(explicit) {
  const runnable = (p) => {
    try {
      accessSync(p, constants.X_OK);
      return statSync(p).isFile();
    } catch {
      return false;
    }
  };
  if (explicit) {
    if (runnable(explicit)) return explicit;
    throw new FfmpegMissing(`no ffmpeg at ${explicit}: install Debian's ffmpeg (apt-get install ffmpeg) or name another`);
  }
  for (const dir of (process.env.PATH || '').split(delimiter)) {
    if (dir && runnable(join(dir, 'ffmpeg'))) return join(dir, 'ffmpeg');
  }
  throw new FfmpegMissing(
    "no ffmpeg on PATH: install Debian's ffmpeg (scripts/setup.sh, or apt-get install ffmpeg), " +
      'or name one with --ffmpeg PATH',
  );
}

// ffmpeg's arguments for frames DIR/frame_NNNNN.png at fps into out: a GIF with its own palette
// (palettegen over all frames, then paletteuse; far cleaner than the default web palette on
// the viewer's flat colours), looping; an MP4 as H.264 in yuv420p, which every player reads
// and which wants even sides.
export function ffmpegArgs(dir, fps, kind, out) {
  const input = ['-hide_banner', '-loglevel', 'error', '-y', '-framerate', String(fps), '-i', join(dir, 'frame_%05d.png')];
  if (kind === 'gif') {
    const graph = '[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a';
    return [...input, '-filter_complex', graph, '-loop', '0', '-f', 'gif', out];
  }
  return [
    ...input,
    '-vf', 'crop=trunc(iw/2)*2:trunc(ih/2)*2',
    '-c:v', 'libx264', '-pix_fmt', 'yuv420p', '-preset', 'medium', '-crf', '20',
    '-movflags', '+faststart', '-f', 'mp4', out,
  ];
}

// Runs ffmpeg; resolves when it succeeded, rejects with its last lines of error output.
export function runFfmpeg(ffmpeg, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(ffmpeg, args, { stdio: ['ignore', 'ignore', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d) => (err = (err + d).slice(-4000)));
    child.on('error', (e) => reject(new Error(`ffmpeg did not start: ${e.message}`)));
    child.on('exit', (code, signal) => {
      if (code === 0) return resolve();
      const tail = err.trim().split('\n').slice(-3).join(' | ');
      reject(new Error(`ffmpeg failed (${signal ?? `exit ${code}`}): ${tail || 'no message'}`));
    });
  });
}
