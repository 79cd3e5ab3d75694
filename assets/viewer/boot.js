// nutate — the viewer's loader: the module sources in this page become blob: modules, their
// imports pointed at one another, so the page fetches nothing and works from file://.
(function () {
  'use strict';
  const text = (id) => document.getElementById(id).textContent;
  const module = (code, map) => {
    for (const [from, to] of map) code = code.split(from).join(to);
    return URL.createObjectURL(new Blob([code], { type: 'text/javascript' }));
  };
  const three = module(text('nt-three'), []);
  const it = ["from 'three'", "from '" + three + "'"];
  const bgu = module(text('nt-bgu'), [it]);
  const loader = module(text('nt-gltf-loader'), [it, ["from '../utils/BufferGeometryUtils.js'", "from '" + bgu + "'"]]);
  const orbit = module(text('nt-orbit'), [it]);
  const viewer = module(text('nt-viewer'), [it,
    ["from 'three/addons/loaders/GLTFLoader.js'", "from '" + loader + "'"],
    ["from 'three/addons/controls/OrbitControls.js'", "from '" + orbit + "'"]]);
  import(viewer).catch((e) => {
    console.error('nutate viewer: ' + e);
    document.getElementById('title').textContent = 'This page could not start: ' + e;
  });
})();
