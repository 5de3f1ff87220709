// The links the page hands out (Share, the lecture sequence, every export's provenance): to the
// page's public address when the build sets one (`VITE_PUBLIC_URL=https://… npm run build`),
// else to this page's own address; and a link that points at this computer (file://,
// localhost) says so instead of passing for a shareable one.

/** The public address set at build time ('' when none), with a trailing slash. */
const RAW = ((import.meta.env.VITE_PUBLIC_URL as string | undefined) ?? '').trim();
const PUBLIC_URL = RAW && !RAW.endsWith('/') ? `${RAW}/` : RAW;

/** The page's address without query or hash: the public one when set. */
export function pageAddress(): string {
  if (PUBLIC_URL) return PUBLIC_URL;
  return location.origin === 'null' ? location.href.split(/[?#]/)[0] : `${location.origin}${location.pathname}`;
}

/** Does a link of this page open only on this computer? */
export function isLocal(): boolean {
  if (PUBLIC_URL) return false;
  const host = location.hostname;
  return location.protocol === 'file:' || host === 'localhost' || host === '::1' || host === '[::1]' || /^127\./.test(host) || host.endsWith('.local');
}

/** What a person is told beside a local link. */
export const LOCAL_NOTE =
  'This link points at this computer (a file or localhost): it opens only here. A build with VITE_PUBLIC_URL set hands out its public address instead.';

/** The link that reproduces the state now: the address, the query (`encoded`, from `?`) and the
 *  view in the hash. */
export function linkFor(encoded: string, hash = location.hash): string {
  return `${pageAddress()}${encoded}${hash}`;
}

/** An export's provenance link: the current link (flush the store's URL first), and a word when
 *  it is local. */
export function provenanceLink(): string {
  const link = linkFor(location.search);
  return isLocal() ? `${link} (local: opens only on this computer)` : link;
}
