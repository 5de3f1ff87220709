// Serve dist/ with `vite preview` on a free port for the browser tests.
export { startPreview as startServer } from '../../scripts/chromium.mjs';
