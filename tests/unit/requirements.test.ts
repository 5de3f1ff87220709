// What `npm test` does when a piece it needs is missing: install it, or stop with one line.
import { spawnSync } from 'node:child_process';
import { chmodSync, existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { pinnedToolchain, plan, type Step } from '../../scripts/requirements.mjs';

const all = ['node_modules', 'cargo', 'clippy', 'rustfmt', 'wasm32', 'wasm-bindgen', 'chromium'];

/** A machine with everything in place; each test takes one piece away. */
function machine(over: Record<string, unknown> = {}) {
  return {
    need: all,
    nodeModules: true,
    cargo: true,
    clippy: true,
    rustfmt: true,
    rustup: true,
    wasmTarget: true,
    wasmBindgen: '0.2.130',
    pinned: '0.2.130',
    chromium: { path: '/usr/bin/chromium', exists: true },
    isRoot: true,
    aptGet: 'apt-get',
    ...over,
  };
}

const step = (f: ReturnType<typeof machine>, what: string): Step => plan(f).find((s) => s.what === what) ?? { what, action: 'ok' };

describe('plan(facts)', () => {
  it('does nothing on a machine that has everything', () => {
    expect(plan(machine()).every((s) => s.action === 'ok')).toBe(true);
  });

  it('installs Chromium with apt-get update and install when root with apt', () => {
    const s = step(machine({ chromium: { path: '/usr/bin/chromium', exists: false } }), 'chromium');
    expect(s.action).toBe('run');
    expect(s.commands).toEqual([
      ['apt-get', 'update'],
      ['apt-get', 'install', '-y', 'chromium'],
    ]);
  });

  it('stops with the one command to run when not root', () => {
    const s = step(machine({ isRoot: false, chromium: { path: '/usr/bin/chromium', exists: false } }), 'chromium');
    expect(s.action).toBe('stop');
    expect(s.line).toContain('sudo apt-get install -y chromium');
    expect(s.line).toContain('CHROMIUM_PATH');
    expect((s.line ?? '').split('\n')).toHaveLength(1);
  });

  it('stops without apt, naming CHROMIUM_PATH and the missing path', () => {
    const s = step(machine({ aptGet: null, chromium: { path: '/opt/none/chrome', exists: false } }), 'chromium');
    expect(s.action).toBe('stop');
    expect(s.line).toContain('/opt/none/chrome');
    expect(s.line).toContain('CHROMIUM_PATH');
  });

  it('runs npm ci when node_modules is missing', () => {
    expect(step(machine({ nodeModules: false }), 'node_modules')).toMatchObject({ action: 'run', commands: [['npm', 'ci', '--no-audit', '--no-fund']] });
  });

  it('adds the wasm32 target with rustup, and stops when there is no rustup', () => {
    expect(step(machine({ wasmTarget: false }), 'wasm32')).toMatchObject({ action: 'run', commands: [['rustup', 'target', 'add', 'wasm32-unknown-unknown']] });
    expect(step(machine({ wasmTarget: false, rustup: false }), 'wasm32')?.action).toBe('stop');
  });

  it('installs wasm-bindgen-cli at the pinned version when it is missing or another version', () => {
    for (const installed of [null, '0.2.100']) {
      const s = step(machine({ wasmBindgen: installed }), 'wasm-bindgen');
      expect(s.action).toBe('run');
      expect(s.commands?.[0]).toEqual(['cargo', 'install', 'wasm-bindgen-cli', '--version', '0.2.130', '--no-default-features']);
    }
  });

  it('stops at once, before anything else of Rust, when cargo is missing', () => {
    const steps = plan(machine({ cargo: false }));
    expect(steps.at(-1)).toMatchObject({ what: 'cargo', action: 'stop' });
    expect(steps.some((s) => s.what === 'wasm-bindgen' || s.what === 'chromium')).toBe(false);
  });

  it('names rustup component add for a missing clippy or rustfmt', () => {
    expect(step(machine({ clippy: false }), 'clippy')?.line).toContain('rustup component add clippy');
    expect(step(machine({ rustfmt: false }), 'rustfmt')?.line).toContain('rustup component add rustfmt');
  });

  it('asks only for what is needed', () => {
    expect(plan(machine({ need: ['chromium'], cargo: false })).map((s) => s.what)).toEqual(['chromium']);
  });
});

describe('node scripts/requirements.mjs chromium', () => {
  const script = join(import.meta.dirname, '../../scripts/requirements.mjs');
  const isRoot = process.getuid?.() === 0;

  it.runIf(isRoot)('with Chromium missing and apt stubbed: runs apt-get update and install, then goes on', () => {
    const dir = mkdtempSync(join(tmpdir(), 'rototaxis-req-'));
    const chromium = join(dir, 'chromium');
    const log = join(dir, 'apt.log');
    // the stub records its calls and "installs" Chromium where CHROMIUM_PATH points
    const stub = join(dir, 'apt-get');
    writeFileSync(stub, `#!/bin/sh\necho "$@" >> ${log}\nif [ "$1" = install ]; then printf '#!/bin/sh\\n' > ${chromium}; chmod +x ${chromium}; fi\n`);
    chmodSync(stub, 0o755);
    const r = spawnSync('node', [script, 'chromium'], { encoding: 'utf8', env: { ...process.env, CHROMIUM_PATH: chromium, ROTOTAXIS_APT_GET: stub } });
    expect(r.status).toBe(0);
    expect(spawnSync('cat', [log], { encoding: 'utf8' }).stdout).toBe('update\ninstall -y chromium\n');
    expect(existsSync(chromium)).toBe(true);
    expect(r.stdout).toContain(`Chromium: ${chromium}`);
  });

  it('with Chromium missing and no apt: stops at once with one line', () => {
    const r = spawnSync('node', [script, 'chromium'], {
      encoding: 'utf8',
      env: { ...process.env, CHROMIUM_PATH: '/nonexistent/chromium', ROTOTAXIS_APT_GET: '' },
    });
    expect(r.status).toBe(1);
    const lines = r.stderr.trim().split('\n');
    expect(lines).toHaveLength(1);
    expect(lines[0]).toBe(
      'npm test cannot run: Chromium is missing at /nonexistent/chromium: install Chromium with your package manager, or set CHROMIUM_PATH to a Chromium binary.',
    );
  });
});

describe('pinnedToolchain', () => {
  it('reads the release rust-toolchain.toml pins, the committed file included', () => {
    expect(pinnedToolchain('[toolchain]\nchannel = "1.95.0"\n')).toBe('1.95.0');
    expect(pinnedToolchain('# no pin\n')).toBeNull();
    expect(pinnedToolchain(null)).toBeNull();
    // the committed pin is the rustc the committed WASM build was stamped with
    expect(pinnedToolchain()).toMatch(/^\d+\.\d+\.\d+$/);
  });
});
