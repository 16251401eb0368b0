// A classic (non-module) script on purpose: opened from file://, Chromium blocks the pages'
// module scripts and textures (CORS), so only a plain script can still tell the student what
// to do instead of leaving a blank canvas.
(function () {
  if (location.protocol !== 'file:') return;
  const page = location.pathname.split('/').pop() || 'simpleTexture.html';
  const command = 'python3 -m http.server 8000';
  const url = 'http://localhost:8000/' + page;
  function show() {
    const box = document.createElement('div');
    box.id = 'file-protocol-banner';
    box.className = 'lab-banner';
    box.innerHTML =
      '<h1>Abre esta página desde un servidor local · Open this page from a local server</h1>' +
      '<p>El navegador bloquea los módulos y las texturas en <code>file://</code>. En la carpeta de la práctica, ejecuta:</p>' +
      '<p>The browser blocks modules and textures on <code>file://</code>. In the lab folder, run:</p>' +
      '<pre></pre><p>→ <a></a></p>';
    box.querySelector('pre').textContent = command;
    const link = box.querySelector('a');
    link.textContent = url;
    link.href = url;
    document.body.appendChild(box);
  }
  if (document.body) show();
  else document.addEventListener('DOMContentLoaded', show);
})();
