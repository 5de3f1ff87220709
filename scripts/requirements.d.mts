export interface Step {
  what: string;
  action: 'ok' | 'run' | 'stop';
  commands?: string[][];
  line?: string;
}
export interface Facts {
  need: string[];
  nodeModules: boolean;
  cargo: boolean;
  clippy: boolean;
  rustfmt: boolean;
  rustup: boolean;
  wasmTarget: boolean;
  wasmBindgen: string | null;
  pinned: string;
  chromium: { path: string; exists: boolean };
  isRoot: boolean;
  aptGet: string | null;
}
export const DEFAULT_CHROMIUM: string;
export function pinnedWasmBindgen(): string;
export function plan(facts: Facts): Step[];
export function facts(need: string[], env?: NodeJS.ProcessEnv): Facts;
export function chromiumPath(env?: NodeJS.ProcessEnv): string;
export function ensure(need: string[], env?: NodeJS.ProcessEnv): NodeJS.ProcessEnv;
export function pinnedToolchain(text?: string | null): string | null;
