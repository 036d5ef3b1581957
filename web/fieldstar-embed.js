// fieldstar-embed.js: <fieldstar-view>, the fieldstar demo in another page, from any origin.
//
//   <script src="https://example.org/fieldstar/fieldstar-embed.js"></script>
//   <fieldstar-view src="https://example.org/fieldstar/index.html" scenario="case2" algo="hybrid"
//                   ui="minimal" style="height:420px"></fieldstar-view>
//   const api = await document.querySelector('fieldstar-view').ready;
//   const run = await api.plan({scenario: 'case1', algo: 'apf'});   // run.status, run.length, ...
//
// The element makes an iframe of `src` (its hash, a permalink #s=..., is kept) with every other
// attribute as a URL parameter (scenario, algo, mode, start, goal, ui, speed, layers, any planner
// parameter by its CLI flag name). `element.ready` is a Promise of {plan(options), state(),
// load(options), permalink(), replay(iteration)}, each returning a Promise; a failure rejects with the page's
// message. It talks to the page with postMessage: requests {fieldstar: 1, id, method, options}
// go to the iframe's origin only, and only replies from that window and that origin are read.
// The message format is in docs/embedding.md, for pages that make their own iframe. At most
// MAX_PENDING requests wait for their answers (past it a call rejects at once, naming the limit,
// as the page does past its own queue), an answer larger than MAX_REPLY_CHARS is refused, and a
// reload of the page rejects what it had not answered.
//
// `loading="lazy"` makes the iframe only when the element comes within a screen's height of the
// viewport (IntersectionObserver; at once where there is none), one lazy view at a time. The
// element's own children (a static figure, for readers without JavaScript) stay on show under the
// iframe until the demo is ready, and stay alone when it cannot start. Views of one page whose
// demo has the page's origin share one compile of the wasm (compiledModule). `FieldstarView.version` and `element.version` are
// the build's version (the CMake project version). The npm package's ES-module entry
// (fieldstar-view.js) is this file with its exports appended (web/CMakeLists.txt).
(function () {
  'use strict';
  if (typeof window === 'undefined' || !window.customElements || window.customElements.get('fieldstar-view')) return;

  // Attributes that are the element's own, not URL parameters.
  var OWN = { src: 1, id: 1, 'class': 1, style: 1, title: 1, width: 1, height: 1, hidden: 1, slot: 1, tabindex: 1,
              loading: 1 };
  // The build's version, written in by the build (web/CMakeLists.txt) from the CMake project version.
  var VERSION = '@FIELDSTAR_VERSION@';
  // How near the viewport a loading="lazy" element starts: one viewport's height above and below.
  var LAZY_MARGIN = '100% 0px';
  // How long ready waits for the page to answer [ms]: the wasm download and start-up included.
  var READY_TIMEOUT_MS = 120000;
  // Requests waiting for an answer: the page's own queue holds as many (web/shell/index.html).
  var MAX_PENDING = 32;
  // The largest answer read [characters, about what JSON writes] and its values: a plan() with its
  // path on a 4096 x 4096 maze is about 20 MB and 1.7 M values.
  var MAX_REPLY_CHARS = 64 * 1024 * 1024;
  var MAX_REPLY_VALUES = 1 << 23;
  var MAX_ERROR_CHARS = 1000;

  // The size of an answer (as index.html's optionsSize, without recursion), or why it is refused.
  function replySize(value) {
    var stack = [value], chars = 0, values = 0;
    while (stack.length) {
      var v = stack.pop();
      if (++values + stack.length > MAX_REPLY_VALUES) return 'more than ' + MAX_REPLY_VALUES + ' values';
      if (typeof v === 'string') chars += v.length + 2;
      else if (Array.isArray(v)) {
        if (values + stack.length + v.length > MAX_REPLY_VALUES) return 'more than ' + MAX_REPLY_VALUES + ' values';
        chars += 2 + v.length;
        for (var i = 0; i < v.length; ++i) stack.push(v[i]);
      } else if (v !== null && typeof v === 'object') {
        chars += 2;
        for (var key in v) {
          if (!Object.prototype.hasOwnProperty.call(v, key)) continue;
          if (values + stack.length >= MAX_REPLY_VALUES) return 'more than ' + MAX_REPLY_VALUES + ' values';
          chars += key.length + 4;
          stack.push(v[key]);
        }
      } else chars += 8;
      if (chars > MAX_REPLY_CHARS) return 'larger than ' + MAX_REPLY_CHARS + ' characters';
    }
    return '';
  }

  function pageUrl(element) {
    var src = element.getAttribute('src');
    if (!src) throw new Error('<fieldstar-view> needs a src attribute (the URL of the demo\'s index.html)');
    var url = new URL(src, document.baseURI);
    for (var i = 0; i < element.attributes.length; ++i) {
      var a = element.attributes[i];
      if (OWN[a.name] || /^(on|aria-|data-)/.test(a.name)) continue;
      url.searchParams.set(a.name, a.value);
    }
    return url;
  }

  // With `loading="lazy"`, waits until `element` comes near the viewport, then calls start();
  // returns false when it need not wait (not lazy, no IntersectionObserver, or already near).
  function deferUntilNear(element, start) {
    if (element._near || element.getAttribute('loading') !== 'lazy' || typeof IntersectionObserver !== 'function') return false;
    if (element._nearObserver || element._queued) return true;
    if (nearTheViewport(element)) {  // now, from the layout: an observer would wait for the first paint
      element._queued = true;
      startInTurn(element, function () { element._near = true; start(); });
      return true;
    }
    element._nearObserver = new IntersectionObserver(function (entries) {
      if (!entries.some(function (e) { return e.isIntersecting; })) return;
      element._nearObserver.disconnect();
      element._nearObserver = null;
      element._near = true;
      if (element.isConnected) startInTurn(element, start);
    }, { rootMargin: LAZY_MARGIN });
    element._nearObserver.observe(element);
    return true;
  }

  // Within LAZY_MARGIN of the viewport: less than a viewport height above or below it.
  function nearTheViewport(element) {
    var r = element.getBoundingClientRect(), h = window.innerHeight || document.documentElement.clientHeight;
    return r.bottom >= -h && r.top <= 2 * h;
  }

  // Lazy views start one at a time, the one nearest the viewport first, the next once the one before
  // is ready (or has failed): started together they share the CPU, and the view a reader sees first
  // would be ready last. The choice waits for a task, so the views that came near in one scroll
  // (their observers' callbacks come in any order) are all in the queue.
  var startQueue = [];
  var starting = null;
  var choosing = false;
  function startInTurn(element, start) {
    startQueue.push({ element: element, start: start });
    if (choosing) return;
    choosing = true;
    setTimeout(function () { choosing = false; startNext(); }, 0);
  }
  // How far the element is from the viewport [px], or minus how much of it shows: smaller is nearer.
  function distanceToViewport(element) {
    var r = element.getBoundingClientRect(), h = window.innerHeight || document.documentElement.clientHeight;
    return r.bottom < 0 ? -r.bottom : r.top > h ? r.top - h : -(Math.min(r.bottom, h) - Math.max(r.top, 0));
  }
  function startNext() {
    if (starting) return;
    startQueue = startQueue.filter(function (q) { return q.element.isConnected; });
    if (!startQueue.length) return;
    var best = 0;
    for (var i = 1; i < startQueue.length; ++i)
      if (distanceToViewport(startQueue[i].element) < distanceToViewport(startQueue[best].element)) best = i;
    var item = startQueue.splice(best, 1)[0];
    starting = item.element;
    item.start();
    var done = function () { startedOne(item.element); };
    item.element.ready.then(done, done);
  }
  // `element` is ready, failed or was removed: the next may start.
  function startedOne(element) {
    if (starting !== element) return;
    starting = null;
    startNext();
  }

  // The iframe covers the element; its children (the fallback figure) stay under it, on show
  // until the demo is ready (the iframe is transparent until then) and alone if it fails.
  function layFrameOverFallback(element, frame) {
    if (!element.children.length) return;
    if (!element.style.position) element.style.position = 'relative';
    frame.style.position = 'absolute';
    frame.style.inset = '0';
    frame.style.opacity = '0';
    element.ready.then(function () {
      frame.style.opacity = '1';
      for (var i = 0; i < element.children.length; ++i)
        if (element.children[i] !== frame) element.children[i].setAttribute('aria-hidden', 'true');
    }, function () { frame.style.visibility = 'hidden'; });
  }

  // Where the iframe has this page's origin, its own fieldstarReady says at once when the demo runs
  // (the "ready" reply, a posted message, waits behind the rendering of the demo's first frames:
  // 0.1-0.4 s in headless Chromium with SwiftShader, docs/performance.md); elsewhere the reply does.
  function watchSameOriginReady(frame, resolve, reject) {
    var ready = null;
    try { ready = frame.contentWindow.fieldstarReady; } catch (e) { return; }  // another origin
    if (ready && typeof ready.then === 'function') ready.then(function () { resolve(); }, reject);
  }

  // The wasm of the views of this page, compiled once per URL (their pages ask for it when they
  // have this page's origin: web/shell/index.html, instantiateShared): fetched and compiled while it
  // downloads, kept for the page's life (in this page, so no view's page is kept alive with it). A
  // failed compile is forgotten, so a later view tries again. `onBytes(n)` hears the download.
  var compiled = {};   // url -> Promise of the WebAssembly.Module
  var listeners = {};  // url -> the onBytes callbacks while it downloads
  function compiledModule(url, onBytes) {
    if (!compiled[url]) {
      listeners[url] = [];
      compiled[url] = fetch(url, { credentials: 'same-origin' }).then(function (response) {
        if (!response.ok) throw new Error(url + ': HTTP ' + response.status);
        if (!response.body || typeof TransformStream !== 'function' || typeof WebAssembly.compileStreaming !== 'function')
          return response.arrayBuffer().then(WebAssembly.compile);
        var received = 0;
        var counted = response.body.pipeThrough(new TransformStream({ transform: function (chunk, out) {
          received += chunk.length;
          (listeners[url] || []).forEach(function (f) { f(received); });
          out.enqueue(chunk);
        } }));
        return WebAssembly.compileStreaming(new Response(counted, { headers: { 'Content-Type': 'application/wasm' } }));
      });
      compiled[url].then(function () { delete listeners[url]; }, function () { delete compiled[url]; delete listeners[url]; });
    }
    if (typeof onBytes === 'function' && listeners[url]) listeners[url].push(onBytes);
    return compiled[url];
  }

  class FieldstarView extends HTMLElement {
    static get version() { return VERSION; }
    /** The compiled wasm at `url`, shared by this page's views (see compiledModule above). */
    static compiledModule(url, onBytes) { return compiledModule(url, onBytes); }
    get version() { return VERSION; }

    constructor() {
      super();
      var self = this;
      this._pending = new Map();
      this._nextId = 1;
      this._frame = null;
      this._origin = '';
      this.ready = new Promise(function (resolve, reject) { self._resolveReady = resolve; self._rejectReady = reject; });
      this.ready.catch(function () {});  // callers may still catch it
      this._onMessage = this._onMessage.bind(this);
    }

    connectedCallback() {
      if (this._frame || deferUntilNear(this, this.connectedCallback.bind(this))) return;
      var self = this;
      var url;
      try {
        url = pageUrl(this);
      } catch (e) {
        this._rejectReady(e);
        return;
      }
      this._origin = url.origin;
      if (!this.style.display) this.style.display = 'block';
      // 440 px high unless the page's CSS or the element's content (a fallback figure) sizes it.
      if (!this.style.height && !this.getAttribute('height') && !this.getBoundingClientRect().height) this.style.height = '440px';
      var frame = document.createElement('iframe');
      frame.src = url.href;
      frame.title = this.getAttribute('title') || 'fieldstar path planning demo';
      frame.setAttribute('allow', 'clipboard-write');
      frame.style.cssText = 'width:100%;height:100%;border:0;display:block;background:#1c1c21';
      layFrameOverFallback(this, frame);
      this._frame = frame;
      window.addEventListener('message', this._onMessage);
      this.appendChild(frame);
      var timer = setTimeout(function () {
        self._rejectReady(new Error('fieldstar: ' + url.href + ' did not answer within ' + READY_TIMEOUT_MS / 1000 + ' s'));
      }, READY_TIMEOUT_MS);
      // The page answers "ready" once its demo runs (or with the reason it cannot); ask on each load.
      // A load after the first is a reload (a permalink opened inside it): what the old page had
      // not answered, it never will.
      frame.addEventListener('load', function () {
        self._rejectPending('fieldstar: the page reloaded before it answered');
        var answered = function () { clearTimeout(timer); self._resolveReady(self._api()); };
        var failed = function (e) { clearTimeout(timer); self._rejectReady(e); };
        watchSameOriginReady(frame, answered, failed);
        self._call('ready').then(answered, failed);
      });
    }

    disconnectedCallback() {
      if (this._nearObserver) { this._nearObserver.disconnect(); this._nearObserver = null; }
      var self = this;
      startQueue = startQueue.filter(function (q) { return q.element !== self; });
      this._queued = false;
      startedOne(this);
      window.removeEventListener('message', this._onMessage);
      this._rejectPending('fieldstar: the <fieldstar-view> was removed');
    }

    _rejectPending(message) {
      this._pending.forEach(function (p) { p.reject(new Error(message)); });
      this._pending.clear();
    }

    _api() {
      var self = this;
      return {
        plan: function (options) { return self._call('plan', options || {}); },
        state: function () { return self._call('state'); },
        load: function (options) { return self._call('load', options || {}); },
        permalink: function () { return self._call('permalink'); },
        replay: function (iteration) { return self._call('replay', iteration === undefined ? null : iteration); },
        iframe: self._frame
      };
    }

    _call(method, options) {
      var self = this;
      return new Promise(function (resolve, reject) {
        if (!self._frame || !self._frame.contentWindow) { reject(new Error('fieldstar: no iframe yet')); return; }
        if (self._pending.size >= MAX_PENDING) {
          reject(new Error('fieldstar: ' + self._pending.size + ' requests are waiting for the page (at most ' +
                           MAX_PENDING + '); this ' + method + ' request was refused: wait for answers before sending more'));
          return;
        }
        var id = self._nextId++;
        self._pending.set(id, { resolve: resolve, reject: reject });
        var message = { fieldstar: 1, id: id, method: method };
        if (options !== undefined) message.options = options;
        self._frame.contentWindow.postMessage(message, self._origin);
      });
    }

    // Only an answer to a request still waiting, from the iframe's window and origin, is read:
    // anything else is dropped before its data is looked at or at the first field that is wrong.
    _onMessage(event) {
      if (!this._frame || event.source !== this._frame.contentWindow || event.origin !== this._origin) return;
      var m = event.data;
      if (!m || typeof m !== 'object' || m.fieldstar !== 1 || (typeof m.id !== 'number') || !this._pending.has(m.id)) return;
      var p = this._pending.get(m.id);
      this._pending.delete(m.id);
      if (m.error !== undefined) {
        p.reject(new Error(typeof m.error === 'string' ? m.error.slice(0, MAX_ERROR_CHARS) : 'fieldstar: the page failed'));
        return;
      }
      var problem = replySize(m.result);
      if (problem) p.reject(new Error('fieldstar: the page\'s answer is ' + problem + '; the element reads at most ' +
                                      MAX_REPLY_CHARS + ' characters and ' + MAX_REPLY_VALUES + ' values'));
      else p.resolve(m.result);
    }
  }

  window.customElements.define('fieldstar-view', FieldstarView);
})();
