// Boot of the self-contained replay page (page_build.py): inflates the gzip+base64
// assets, puts the JS modules behind an import map of blob: URLs and starts
// 'syncarm/replay.js' with the inflated data. A classic script, so that the import map
// exists before the first module is resolved.
(async () => {
  const status = document.getElementById('status');
  performance.mark('boot');  // load phases, shown as #load_phases (replay.js)
  function fromBase64(text) {
    if (Uint8Array.fromBase64) return Uint8Array.fromBase64(text);  // native where there
    const s = atob(text), bin = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bin[i] = s.charCodeAt(i);
    return bin;
  }
  async function inflate(id) {
    const el = document.getElementById(id);
    if (!el) throw new Error('the page lacks the asset ' + id);
    const bin = fromBase64(el.textContent);
    const stream = new Blob([bin]).stream().pipeThrough(new DecompressionStream('gzip'));
    return new Response(stream).arrayBuffer();
  }
  try {
    const meta = JSON.parse(new TextDecoder().decode(await inflate('data:meta')));
    const [csv, ...sources] = await Promise.all(['data:csv', ...meta.modules.map((m) => 'module:' + m)].map(inflate));
    const imports = {};
    meta.modules.forEach((spec, i) => {
      imports[spec] = URL.createObjectURL(new Blob([sources[i]], { type: 'text/javascript' }));
    });
    performance.mark('inflated');
    const map = document.createElement('script');
    map.type = 'importmap';
    map.textContent = JSON.stringify({ imports });
    document.head.appendChild(map);
    const replay = await import('syncarm/replay.js');
    performance.mark('modules');
    replay.start(meta, new TextDecoder().decode(csv));
  } catch (e) {
    status.textContent = 'failed: ' + e.message;
    document.body.dataset.error = String(e.stack || e);
    throw e;
  }
})();
