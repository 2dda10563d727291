// The offline copy of the simulator (issue 11): after a first visit the page and its files
// come from this cache, so that a school network that drops does not stop a lesson.
//
// This is a template: at every Trunk build, scripts/service-worker writes it into dist/ with
// the build's files in FILES and, in VERSION, a digest of their contents (the wasm, js and css
// names carry Trunk's content hashes; index.html is digested too). A new build is therefore a
// new worker, which the browser installs beside the running one; the page then says that a
// newer version is ready and reloads into it when asked (index.html). A development build
// (`trunk serve`) gets an empty FILES: no cache, every request goes to the network.
const VERSION = "__VERSION__";
const FILES = __FILES__;
const CACHE = `rocket-sim-${VERSION}`;
const PREFIX = "rocket-sim-";

self.addEventListener("install", (event) => {
  if (FILES.length === 0) {
    self.skipWaiting();
    return;
  }
  // Fetched afresh (not from the HTTP cache), so that the cache holds exactly this build.
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(FILES.map((file) => new Request(file, { cache: "reload" })))),
  );
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    (async () => {
      for (const key of await caches.keys()) {
        if (key.startsWith(PREFIX) && key !== CACHE) await caches.delete(key);
      }
      await self.clients.claim();
    })(),
  );
});

// The page's "Reload to update" button: the waiting worker takes over, the page reloads.
self.addEventListener("message", (event) => {
  if (event.data === "update") self.skipWaiting();
});

self.addEventListener("fetch", (event) => {
  const request = event.request;
  if (FILES.length === 0 || request.method !== "GET" || new URL(request.url).origin !== location.origin) return;
  // Any navigation within the scope is the one page (its state lives in the URL's fragment and
  // in the browser's storage, neither of which is part of the request).
  const key = request.mode === "navigate" ? new URL("./", self.registration.scope).href : request;
  event.respondWith(
    caches.open(CACHE).then((cache) => cache.match(key, { ignoreSearch: request.mode === "navigate" })).then((hit) => hit ?? fetch(request)),
  );
});
