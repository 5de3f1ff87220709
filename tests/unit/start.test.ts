// `npm start` opens a browser only where one can be opened (vite.config.ts): elsewhere it prints
// the URL alone, not a "spawn xdg-open ENOENT" stack trace after it.
import { describe, expect, it } from 'vitest';
import { canOpenBrowser } from '../../vite.config';

describe('npm start', () => {
  it('opens a browser on a desktop, never in CI, with NO_OPEN or without a display', () => {
    expect(canOpenBrowser({}, 'darwin')).toBe(true);
    expect(canOpenBrowser({}, 'win32')).toBe(true);
    expect(canOpenBrowser({ CI: 'true' }, 'darwin')).toBe(false);
    expect(canOpenBrowser({ NO_OPEN: '1' }, 'win32')).toBe(false);
    // a Linux server: no display, so no xdg-open is tried
    expect(canOpenBrowser({ PATH: '/usr/bin:/bin' }, 'linux')).toBe(false);
    // a display but no xdg-open on the PATH
    expect(canOpenBrowser({ DISPLAY: ':0', PATH: '/nonexistent' }, 'linux')).toBe(false);
  });
});
