import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

/**
 * The built site's Content-Security-Policy. Scripts, workers, stylesheets and fonts
 * come from the site itself (KaTeX's fonts are bundled); `?bvh=` may fetch any http(s)
 * URL. The dev server gets none: Vite's client injects <style> elements for CSS and
 * hot reload. frame-ancestors cannot be set in a meta tag (browsers ignore it there):
 * a host sends it as an HTTP header (see the README).
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "worker-src 'self'",
  // <style> elements and stylesheets: the site's own only (style-src-elem). style= attributes
  // fall back to style-src, which allows them: KaTeX's HTML places every glyph with one, and
  // the lesson text is KaTeX HTML. A browser without style-src-elem applies style-src to
  // both, so it still draws the formulas (it then allows inline <style> too).
  "style-src 'self' 'unsafe-inline'",
  "style-src-elem 'self'",
  // data: for the icon font inside lil-gui's own stylesheet, bundled with the site's CSS.
  "font-src 'self' data:",
  "img-src 'self' data: blob:",
  "connect-src 'self' http: https:",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

/** Puts the policy right after the charset in the built index.html, before any script or stylesheet it governs. */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'kinelab-content-security-policy',
    apply: 'build',
    transformIndexHtml(html) {
      const charset = /<meta charset="[^"]*"\s*\/?>/i.exec(html);
      if (!charset) throw new Error('index.html has no <meta charset>: the Content-Security-Policy goes after it');
      const at = charset.index + charset[0].length;
      const meta = `\n    <meta http-equiv="Content-Security-Policy" content="${CONTENT_SECURITY_POLICY}" />`;
      return html.slice(0, at) + meta + html.slice(at);
    },
  };
}

// base './' makes every asset URL relative, so the built site works from any
// base path (/, /sub/kinelab/, a file server's folder) with no server code.
export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy()],
  resolve: {
    alias: {
      // lil-gui's package exports only its script; its stylesheet is bundled (injectStyles: false), not injected.
      'lil-gui/dist/lil-gui.css': fileURLToPath(new URL('./node_modules/lil-gui/dist/lil-gui.css', import.meta.url)),
    },
  },
  build: {
    outDir: 'dist',
    target: 'es2022',
    sourcemap: true,
    chunkSizeWarningLimit: 1200,
  },
  worker: { format: 'es' },
  server: { port: 5173 },
  preview: { port: 4173 },
});
