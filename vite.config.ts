import { defineConfig } from 'vite';

// base './' makes every asset URL relative, so the built site works from any
// base path (/, /sub/kinelab/, a file server's folder) with no server code.
export default defineConfig({
  base: './',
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
