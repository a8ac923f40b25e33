// The 3D view of a segmented mesh, for the pages that mesh-render's `viewer_html` writes.
//
// Built by build.sh into one classic script (an IIFE, no ES modules) so that a page opened from
// file:// works offline: Chromium refuses module imports and fetch() of local files there. The
// page carries its data as JSON in <script type="application/json" id="meshseg-data"> (the
// format is documented in mesh-render's src/viewer.rs) and calls MeshsegViewer.start().
//
// One canvas, one camera and one OrbitControls; each pane (our segmentation, the human one) is
// drawn into its own viewport with the same camera, so both turn together. After the first
// frame the page reads its pixels back (preserveDrawingBuffer) and writes the result into
// <body data-viewer-status="ok|error: ..." data-drawn-pixels="N">, for tests and for people.
//
// A pane with a part tree gets the part-count slider (#meshseg-parts): it recolours the pane
// with the labelling cut from the tree (treeCutter, the rule of part_labels::PartTree::labels),
// highlights the list's nodes that are in, reads #parts=N from the URL on load, and writes
// <body data-parts data-segments data-labels-hash> (FNV-1a over the labels as u32 LE).

import {
  AmbientLight,
  BufferAttribute,
  BufferGeometry,
  Color,
  DataTexture,
  DirectionalLight,
  DoubleSide,
  Group,
  Line,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
  Points,
  PointsMaterial,
  RGBAFormat,
  SRGBColorSpace,
  Scene,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

function setStatus(s) {
  document.body.setAttribute("data-viewer-status", s);
  const el = document.getElementById("meshseg-status");
  if (el) el.textContent = s === "ok" ? "" : s;
}

window.addEventListener("error", (e) => setStatus("error: " + (e.message || e)));

function bytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

// Little-endian typed arrays from base64 ("u8", "u16", "u32").
function typed(b64, type) {
  const b = bytes(b64);
  const dv = new DataView(b.buffer);
  if (type === "u8") return b;
  if (type === "u16") {
    const a = new Uint16Array(b.length / 2);
    for (let i = 0; i < a.length; i++) a[i] = dv.getUint16(2 * i, true);
    return a;
  }
  if (type === "u32") {
    const a = new Uint32Array(b.length / 4);
    for (let i = 0; i < a.length; i++) a[i] = dv.getUint32(4 * i, true);
    return a;
  }
  throw new Error("unknown array type " + type);
}

// Vertex positions from u16 quantised over the bounding box.
function positions(p) {
  const q = typed(p.data, "u16");
  const out = new Float32Array(q.length);
  for (let i = 0; i < q.length; i++) {
    const k = i % 3;
    out[i] = p.min[k] + (q[i] / 65535) * (p.max[k] - p.min[k]);
  }
  return out;
}

// Palette colours are sRGB bytes; three.js works in linear light and converts on output.
function rgb(c) {
  return new Color().setRGB(c[0] / 255, c[1] / 255, c[2] / 255, SRGBColorSpace);
}

// A round dot for point sprites (alpha-tested disc).
let dotTexture = null;
function dot() {
  if (dotTexture) return dotTexture;
  const n = 64;
  const a = new Uint8Array(n * n * 4);
  for (let y = 0; y < n; y++) {
    for (let x = 0; x < n; x++) {
      const r = Math.hypot(x + 0.5 - n / 2, y + 0.5 - n / 2) / (n / 2);
      const i = 4 * (y * n + x);
      const ring = r > 0.75 && r <= 1;
      a[i] = a[i + 1] = a[i + 2] = ring ? 0 : 255; // the material's colour inside, dark ring
      a[i + 3] = r <= 1 ? 255 : 0;
    }
  }
  dotTexture = new DataTexture(a, n, n, RGBAFormat);
  dotTexture.needsUpdate = true;
  return dotTexture;
}

// One scene per pane: the mesh coloured per face by the pane's labels, and its layers.
function paneScene(data, pos, index, pane) {
  const faces = index.length / 3;
  const labels = pane.labels ? typed(pane.labels.data, pane.labels.type) : null;
  const lin = pane.colors.map((c) => {
    const l = rgb(c);
    return [l.r, l.g, l.b];
  });
  // Flat colours per face need unshared corners.
  const p = new Float32Array(faces * 9);
  const col = new Float32Array(faces * 9);
  for (let f = 0; f < faces; f++) {
    const c = lin[labels ? labels[f] : 0] || lin[0];
    for (let j = 0; j < 3; j++) {
      const v = index[3 * f + j];
      for (let k = 0; k < 3; k++) {
        p[9 * f + 3 * j + k] = pos[3 * v + k];
        col[9 * f + 3 * j + k] = c[k];
      }
    }
  }
  const geo = new BufferGeometry();
  geo.setAttribute("position", new BufferAttribute(p, 3));
  const colorAttr = new BufferAttribute(col, 3);
  geo.setAttribute("color", colorAttr);
  // Recolours the faces by another labelling (the part-count slider).
  function recolour(ls) {
    for (let f = 0; f < faces; f++) {
      const c = lin[ls[f]] || lin[0];
      for (let j = 0; j < 3; j++) {
        for (let k = 0; k < 3; k++) col[9 * f + 3 * j + k] = c[k];
      }
    }
    colorAttr.needsUpdate = true;
  }
  geo.computeVertexNormals();
  const mat = new MeshLambertMaterial({
    vertexColors: true,
    side: DoubleSide,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  });
  const scene = new Scene();
  scene.background = rgb(data.background);
  scene.add(new Mesh(geo, mat));
  scene.add(new AmbientLight(0xffffff, 0.9));
  const layers = {};
  for (const layer of pane.layers || []) {
    const g = new Group();
    for (const pl of layer.polylines) {
      const lg = new BufferGeometry();
      lg.setAttribute("position", new BufferAttribute(new Float32Array(pl.points.flat()), 3));
      const lm = new LineBasicMaterial({ color: rgb(pl.color) });
      g.add(pl.closed ? new LineLoop(lg, lm) : new Line(lg, lm));
    }
    if (layer.points.length > 0) {
      // One Points object per colour and size.
      const by = new Map();
      for (const pt of layer.points) {
        const key = pt.color.join(",") + "/" + pt.radius;
        if (!by.has(key)) by.set(key, { color: pt.color, radius: pt.radius, xyz: [] });
        by.get(key).xyz.push(...pt.position);
      }
      for (const b of by.values()) {
        const pg = new BufferGeometry();
        pg.setAttribute("position", new BufferAttribute(new Float32Array(b.xyz), 3));
        const pm = new PointsMaterial({
          color: rgb(b.color),
          size: 2 * b.radius * window.devicePixelRatio,
          sizeAttenuation: false,
          map: dot(),
          alphaTest: 0.5,
        });
        g.add(new Points(pg, pm));
      }
    }
    g.visible = layer.visible !== false;
    scene.add(g);
    layers[layer.name] = g;
  }
  return { scene, layers, labels, recolour };
}

// The part tree of a pane (see mesh-render's src/viewer.rs): the labelling with n segments,
// cut by the rule of part_labels::PartTree::labels. The first n nodes of the level order are
// in; a face goes to the nearest ancestor-or-self that is in of the node holding it (its
// automatic segment, or the last dropped candidate in that takes it); labels number the
// automatic segments that are in by id (their automatic label order), then the dropped
// candidates that are in by level order.
function treeCutter(tree, autoLabels) {
  const nodes = tree.nodes;
  const taken = nodes.map((n) => (n.taken ? typed(n.taken.data, n.taken.type) : null));
  return function labels(want) {
    const n = Math.min(Math.max(want, tree.min_parts), Math.max(tree.max_parts, tree.min_parts));
    const selected = new Uint8Array(nodes.length);
    for (let i = 0; i < n && i < tree.order.length; i++) selected[tree.order[i]] = 1;
    const up = new Int32Array(nodes.length);
    for (let id = 0; id < nodes.length; id++) {
      let a = id;
      while (!selected[a] && nodes[a].parent !== null) a = nodes[a].parent;
      up[id] = a;
    }
    const number = new Uint32Array(nodes.length).fill(0xffffffff);
    let next = 0;
    for (let id = 0; id < nodes.length; id++) {
      if (selected[id] && nodes[id].auto) number[id] = next++;
    }
    const holder = Uint32Array.from(autoLabels);
    for (let i = 0; i < n && i < tree.order.length; i++) {
      const id = tree.order[i];
      if (nodes[id].auto) continue;
      number[id] = next++;
      if (taken[id]) for (const f of taken[id]) holder[f] = id;
    }
    const out = new Uint32Array(autoLabels.length);
    for (let f = 0; f < out.length; f++) out[f] = number[up[holder[f]]];
    return { parts: n, labels: out };
  };
}

// FNV-1a, 32 bits, over the labels as u32 little-endian; 8 lowercase hex digits.
function labelsHash(ls) {
  let h = 0x811c9dc5;
  for (let f = 0; f < ls.length; f++) {
    const v = ls[f];
    for (let b = 0; b < 4; b++) {
      h ^= (v >>> (8 * b)) & 0xff;
      h = Math.imul(h, 0x01000193) >>> 0;
    }
  }
  return h.toString(16).padStart(8, "0");
}

// The count a URL asks for (#parts=N), else null.
function partsFromHash() {
  const m = /(?:^#|&)parts=(\d+)/.exec(window.location.hash || "");
  return m ? parseInt(m[1], 10) : null;
}

function start() {
  const data = JSON.parse(document.getElementById("meshseg-data").textContent);
  const pos = positions(data.positions);
  const index = typed(data.index.data, data.index.type);
  const canvas = document.getElementById("meshseg-canvas");
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setScissorTest(true);
  const panes = data.panes.map((pane) => paneScene(data, pos, index, pane));

  // Camera: looks at the bounding-box centre along the page's front axis, its up axis up.
  const min = new Vector3(...data.positions.min);
  const max = new Vector3(...data.positions.max);
  const centre = min.clone().add(max).multiplyScalar(0.5);
  const radius = Math.max(max.distanceTo(min) / 2, 1e-9);
  const camera = new PerspectiveCamera(30, 1, radius / 100, radius * 100);
  camera.up.set(...data.up);
  // Far enough that the bounding sphere fits the narrower of the pane's two angles of view.
  const aspect = Math.floor(canvas.clientWidth / panes.length) / Math.max(canvas.clientHeight, 1);
  const half = (15 * Math.PI) / 180;
  const narrow = Math.min(half, Math.atan(Math.tan(half) * aspect));
  const dist = radius / Math.sin(narrow);
  camera.position.copy(centre).add(new Vector3(...data.front).multiplyScalar(dist * 1.05));
  camera.lookAt(centre);
  const light = new DirectionalLight(0xffffff, 2.2);
  light.position.set(-0.4, 0.6, 1.0);
  camera.add(light);
  // Light from the upper left in front, in camera space, wherever the camera turns.
  camera.add(light.target);
  light.target.position.set(0, 0, -1);

  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);
  controls.update();

  function draw() {
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    const r = renderer.getPixelRatio();
    if (canvas.width !== Math.floor(w * r) || canvas.height !== Math.floor(h * r)) {
      renderer.setSize(w, h, false);
    }
    const n = panes.length;
    const pw = Math.floor(w / n);
    camera.aspect = pw / Math.max(h, 1);
    camera.updateProjectionMatrix();
    panes.forEach((p, i) => {
      // A camera can belong to one parent only: hand it (and its light) to this pane's scene.
      p.scene.add(camera);
      renderer.setViewport(i * pw, 0, pw, h);
      renderer.setScissor(i * pw, 0, pw, h);
      renderer.render(p.scene, camera);
    });
  }
  controls.addEventListener("change", draw);
  window.addEventListener("resize", draw);

  for (const box of document.querySelectorAll("input[data-layer]")) {
    const name = box.getAttribute("data-layer");
    box.addEventListener("change", () => {
      for (const p of panes) if (p.layers[name]) p.layers[name].visible = box.checked;
      draw();
    });
  }
  // The part-count slider: recolours its pane from the tree, marks the nodes that are in.
  const treePane = data.panes.findIndex((p) => p.tree);
  if (treePane >= 0) {
    const tree = data.panes[treePane].tree;
    const pane = panes[treePane];
    const cut = treeCutter(tree, pane.labels);
    const colors = data.panes[treePane].colors;
    const slider = document.getElementById("meshseg-parts");
    const value = document.getElementById("meshseg-parts-value");
    const count = document.getElementById("meshseg-tree-count");
    const legend = document.getElementById("meshseg-legend-" + treePane);
    const rows = document.querySelectorAll("#meshseg-tree tr[data-node]");
    const show = (want, fromUser) => {
      const { parts, labels } = cut(want);
      pane.recolour(labels);
      const sizes = new Map();
      for (const l of labels) sizes.set(l, (sizes.get(l) || 0) + 1);
      document.body.setAttribute("data-parts", String(parts));
      document.body.setAttribute("data-segments", String(sizes.size));
      document.body.setAttribute("data-labels-hash", labelsHash(labels));
      if (slider) slider.value = String(parts);
      if (value) value.textContent = String(parts);
      if (count) count.textContent = String(parts);
      for (const r of rows) {
        const lv = parseInt(r.getAttribute("data-level"), 10);
        r.classList.toggle("in", lv > 0 && lv <= parts);
      }
      if (legend) {
        const sw = [...sizes.keys()]
          .sort((a, b) => a - b)
          .map((l) => {
            const c = colors[l] || colors[0];
            return `<span class="sw" style="background:rgb(${c[0]},${c[1]},${c[2]})" title="label ${l}: ${sizes.get(l)} faces"></span>`;
          })
          .join("");
        legend.innerHTML = ` <small>${sizes.size} segment(s)</small> ${sw}`;
      }
      if (fromUser && window.history && window.history.replaceState) {
        try {
          window.history.replaceState(null, "", "#parts=" + parts);
        } catch (e) {
          // file:// pages in some browsers refuse; the hash is only a convenience.
        }
      }
    };
    const asked = partsFromHash();
    show(asked !== null ? asked : tree.start, false);
    if (slider) {
      slider.addEventListener("input", () => {
        show(parseInt(slider.value, 10), true);
        draw();
      });
    }
    window.addEventListener("hashchange", () => {
      const n = partsFromHash();
      if (n !== null) {
        show(n, false);
        draw();
      }
    });
  }

  const reset = document.getElementById("meshseg-reset");
  if (reset) reset.addEventListener("click", () => { controls.reset(); draw(); });
  controls.saveState();

  draw();
  // Count the pixels that differ from the background (the check that something was drawn).
  const gl = renderer.getContext();
  const W = gl.drawingBufferWidth;
  const H = gl.drawingBufferHeight;
  const px = new Uint8Array(W * H * 4);
  gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const bg = data.background;
  let drawn = 0;
  for (let i = 0; i < px.length; i += 4) {
    if (Math.abs(px[i] - bg[0]) + Math.abs(px[i + 1] - bg[1]) + Math.abs(px[i + 2] - bg[2]) > 12) drawn++;
  }
  document.body.setAttribute("data-drawn-pixels", String(drawn));
  document.body.setAttribute("data-canvas-size", `${canvas.clientWidth}x${canvas.clientHeight} ${W}x${H}`);
  if (!document.body.getAttribute("data-viewer-status")) {
    setStatus(drawn > 0 ? "ok" : "error: nothing drawn");
  }
}

window.MeshsegViewer = {
  start() {
    try {
      start();
    } catch (e) {
      setStatus("error: " + (e && e.message ? e.message : e));
      throw e;
    }
  },
};
