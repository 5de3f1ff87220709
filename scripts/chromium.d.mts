import type { Browser, Page } from 'playwright-core';
export const CHROMIUM: string;
export const CHROMIUM_ARGS: string[];
export function launchChromium(): Promise<Browser>;
export function startPreview(mode?: 'test' | 'production'): Promise<{ url: string; close: () => Promise<void> }>;
export function waitIdle(page: Page, timeout?: number): Promise<unknown>;
