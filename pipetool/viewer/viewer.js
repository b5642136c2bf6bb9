// pipetool's interactive view: draws the embedded GLB (the one `pipetool render --out x.glb` writes) with three.js,
// using the JSON beside it (pipetool/viewer/__init__.py: view_meta) for what each node is. Works from file:// and
// makes no request: GLTFLoader.parse reads the bytes in the page; its load(), which fetches, is never called.
(() => {
  "use strict";
  const { THREE, OrbitControls, GLTFLoader } = globalThis.PIPETOOL_THREE;
  const meta = JSON.parse(document.getElementById("pipetool-meta").textContent);
  const $ = (sel) => document.querySelector(sel);
  const stage = $("#stage"), canvas = $("#view"), tip = $("#tip"), status = $("#status"), panel = $("#panel");

  function el(tag, attrs, ...kids) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v == null) continue;
      if (k === "text") e.textContent = v;
      else if (k === "class") e.className = v;
      else e.setAttribute(k, v);
    }
    for (const kid of kids) if (kid != null) e.append(kid);
    return e;
  }
  const rgbCss = (rgba) => `rgb(${rgba[0]}, ${rgba[1]}, ${rgba[2]})`;
  const fixed = (v, digits) => (v == null ? "–" : Number(v).toFixed(digits));

  function fail(message) {
    status.textContent = message;
    status.className = "error";
    document.documentElement.dataset.error = message;
    console.error(`pipetool view: ${message}`);
  }

  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    fail(`this view needs WebGL, which this browser did not give (${e.message})`);
    return;
  }
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const world = new THREE.Scene();
  world.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(meta.yfov_deg, 1, 0.01, 1000);
  const controls = new OrbitControls(camera, canvas);  // left drag orbits, right drag (or shift) pans, wheel zooms
  controls.screenSpacePanning = true;
  world.add(new THREE.HemisphereLight(0xffffff, 0x9a9a9a, 1.9));
  const headlight = new THREE.DirectionalLight(0xffffff, 1.6);  // from the eye, as in the PNG
  camera.add(headlight, headlight.target);
  headlight.position.set(0, 0, 0);
  headlight.target.position.set(0.15, -0.1, -1);
  world.add(camera);

  let pending = false;
  function render() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; renderer.render(world, camera); });
  }
  controls.addEventListener("change", render);

  // Z-up metres (scenes and layouts) to the Y-up world of the GLB: (x, y, z) is shown at (x, z, -y).
  const yUp = (p) => new THREE.Vector3(p[0], p[2], -p[1]);
  const [X, Y, Z] = meta.room;
  const roomCentre = new THREE.Vector3(X / 2, Z / 2, -Y / 2);
  const roomCorners = [];
  for (const x of [0, X]) for (const y of [0, Y]) for (const z of [0, Z]) roomCorners.push(yUp([x, y, z]));

  const diag = Math.hypot(X, Y, Z);
  function clip() {
    // Near and far planes around the room from wherever the eye is (zooming out must not clip it away).
    const d = camera.position.distanceTo(controls.target);
    camera.near = Math.max(d / 1000, 0.005);
    camera.far = d + 2 * diag;
    camera.updateProjectionMatrix();
  }

  let view = "iso";
  function frame(name) {
    // The eye on the preset's direction, as near as it can be with the whole room in the picture (3 % margin).
    const d = meta.views[name];
    const forward = yUp(d).normalize().negate();
    const right = new THREE.Vector3().crossVectors(forward, new THREE.Vector3(0, 1, 0)).normalize();
    const up = new THREE.Vector3().crossVectors(right, forward);
    const ty = Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2) * 0.97, tx = ty * camera.aspect;
    let dist = 0;
    for (const c of roomCorners) {
      const rel = c.clone().sub(roomCentre);
      const depth = rel.dot(forward);
      dist = Math.max(dist, Math.abs(rel.dot(right)) / tx - depth, Math.abs(rel.dot(up)) / ty - depth);
    }
    camera.position.copy(roomCentre).addScaledVector(forward, -dist);
    controls.target.copy(roomCentre);
    controls.maxDistance = 20 * (dist + diag);
    controls.update();
    clip();
    view = name;
    for (const b of document.querySelectorAll("#views button")) b.classList.toggle("on", b.dataset.view === name);
    render();
  }
  // A drag or a scroll that moves the camera leaves the preset view (a plain click, which also starts the
  // controls, does not); the tooltip and the hover glow belong to where the pointer was.
  let moving = false;
  controls.addEventListener("start", () => { moving = true; });
  controls.addEventListener("end", () => { moving = false; });
  controls.addEventListener("change", () => {
    clip();
    tip.hidden = true;
    if (hovered && hovered !== selected) glow(hovered, false);
    hovered = null;
    if (moving || view === null) {
      view = null;
      for (const b of document.querySelectorAll("#views button")) b.classList.remove("on");
    }
  });

  function resize() {
    const w = Math.max(stage.clientWidth, 1), h = Math.max(stage.clientHeight, 1);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    if (view) frame(view); else render();
  }
  new ResizeObserver(resize).observe(stage);

  // ---- the model ----
  const objects = [];      // {object, name, info, keys}
  const hidden = new Set();  // legend keys switched off
  const pickable = [];

  function keysOf(info) {
    switch (info.group) {
      case "pipe": case "tee": case "hanger": return [`layout:${info.layout}`, `system:${info.system}`];
      case "obstacle": return [`kind:${info.kind}`];
      case "room": return ["room:walls"];
      case "floor": return ["room:floor"];
      case "port": return ["room:ports", `system:${info.system}`];
      default: return [];
    }
  }
  function applyVisibility() {
    for (const o of objects) o.object.visible = o.keys.every((k) => !hidden.has(k));
    if (selected && !selected.object.visible) select(null);
    render();
  }

  const kindRank = (kind) => meta.kinds.findIndex((k) => k.name === kind);
  function adopt(gltf) {
    const json = gltf.parser.json;
    gltf.scene.traverse((o) => {
      if (!o.isMesh) return;
      let host = o, a = gltf.parser.associations.get(o);
      while ((!a || a.nodes === undefined) && host.parent) { host = host.parent; a = gltf.parser.associations.get(host); }
      const name = a && a.nodes !== undefined ? json.nodes[a.nodes].name : o.name;
      const info = meta.nodes[name] || { group: "other", rgba: [160, 160, 160, 255] };
      // The GLB's vertex colours are these, written as sRGB (as in the PNG and the legend): one material per node.
      const [r, g, b, a8] = info.rgba, alpha = a8 / 255;
      const material = new THREE.MeshStandardMaterial({
        color: new THREE.Color().setRGB(r / 255, g / 255, b / 255, THREE.SRGBColorSpace),
        roughness: 0.85, metalness: 0, flatShading: true, transparent: alpha < 1, opacity: alpha,
        depthWrite: alpha >= 1,
        // Front faces only, translucent walls too: a wall's inner face, where obstacles lie flush with it, is
        // then drawn only where it faces the eye, and there the obstacles' flush faces face away. Obstacles flush
        // with each other (a beam's end on a column): the kind later in the legend wins, so faces do not flicker.
        polygonOffset: info.group === "obstacle", polygonOffsetUnits: -2 * Math.max(kindRank(info.kind), 0),
      });
      o.material.dispose();
      o.material = material;
      if (o.geometry.getAttribute("color")) o.geometry.deleteAttribute("color");
      if (alpha < 1) o.renderOrder = 1;
      const entry = { object: o, name, info, keys: keysOf(info) };
      o.userData.pipetool = entry;
      objects.push(entry);
      if (info.group !== "room" && info.group !== "floor") pickable.push(o);
    });
    world.add(gltf.scene);
  }

  // ---- panel: title, views, legend, details, failed pipes ----
  const title = meta.title;
  document.title = title;
  const views = el("div", { id: "views" });
  for (const name of ["iso", "top", "front", "side"]) {
    const b = el("button", { type: "button", "data-view": name, text: name });
    b.addEventListener("click", () => frame(name));
    views.append(b);
  }
  function toggle(key, label, rgba, count) {
    const box = el("input", { type: "checkbox", "data-key": key });
    box.checked = true;
    box.addEventListener("change", () => { if (box.checked) hidden.delete(key); else hidden.add(key); applyVisibility(); });
    return el("label", {}, box, rgba ? el("span", { class: "swatch", style: `background: ${rgbCss(rgba)}` })
      : el("span", { class: "swatch", style: "background: repeating-linear-gradient(90deg, #ccc 0 3px, #fff 3px 6px)" }),
    el("span", { text: label }), count == null ? null : el("span", { class: "n", text: String(count) }));
  }
  const routedIn = (k) => meta.pipes.filter((p) => p.layout === k && p.status === "routed").length;
  const ofLayout = (k) => meta.pipes.filter((p) => p.layout === k).length;
  const legend = el("div", { class: "legend", id: "legend" });
  if (meta.layouts.length) {
    legend.append(el("h2", { text: meta.layouts.length > 1 ? "Layouts" : "Layout" }));
    meta.layouts.forEach((lay, k) => legend.append(toggle(`layout:${k}`, lay.legend, lay.rgba,
      `${routedIn(k)}/${ofLayout(k)}`)));
  }
  if (meta.systems.length) {
    legend.append(el("h2", { text: "Systems" }));
    for (const s of meta.systems) {
      const n = meta.pipes.filter((p) => p.system === s.name && p.node).length;
      legend.append(toggle(`system:${s.name}`, s.name, meta.by_system ? s.rgba : null, n));
    }
  }
  if (meta.kinds.length) {
    legend.append(el("h2", { text: "Obstacles" }));
    for (const k of meta.kinds) legend.append(toggle(`kind:${k.name}`, k.name, k.rgba, k.count));
  }
  const drawn = (match) => (Object.values(meta.nodes).find(match) || {}).rgba;  // a node's colour, as drawn
  legend.append(el("h2", { text: "Room" }), toggle("room:walls", "walls", drawn((i) => i.group === "room")),
    toggle("room:floor", "floor", drawn((i) => i.group === "floor")),
    toggle("room:ports", "start / end", drawn((i) => i.group === "port" && i.end === "start")));

  const info = el("section", { id: "info" }, el("h2", { text: "Selected" }),
    el("div", { class: "empty", text: "Hover or click a pipe." }));
  const failed = meta.pipes.filter((p) => p.status !== "routed");
  const failedList = el("section", { id: "failed" }, el("h2", { text: `Failed pipes (${failed.length})` }),
    failed.length ? el("ul", {}, ...failed.map((p) => el("li", { "data-pipe": p.id, "data-layout": String(p.layout) },
      el("b", { text: p.id }), ` (${meta.layouts[p.layout].label}, ${p.system}): ${p.reason || "failed"}`)))
      : el("div", { class: "empty", text: "none" }));
  panel.append(el("h1", { text: title }), views, legend, info, failedList,
    el("div", { class: "help", text: "Drag to orbit, right-drag or shift-drag to pan, scroll to zoom. " +
      `Made by pipetool ${meta.pipetool}; needs no network.` }));

  function details(entry) {
    // What `pipetool score` reports for a pipe; for an obstacle, its kind and what the scene says of it.
    const i = entry.info, rows = [];
    if (i.group === "pipe" || i.group === "tee" || i.group === "hanger") {
      const p = meta.pipes.find((q) => q.layout === i.layout && q.id === i.pipe) || {};
      rows.push(["id", p.id], ["layout", meta.layouts[p.layout].label], ["system", p.system],
        ["diameter", p.diameter == null ? "–" : `${Math.round(p.diameter * 1000)} mm`],
        ["length", `${fixed(p.length_m, 2)} m`], ["elbows", p.elbows],
        ["installation distance", `${fixed(p.install_m, 3)} m`], ["cost", fixed(p.cost, 2)]);
      if (p.tees != null) rows.push(["tees", p.tees]);
      if (p.router) rows.push(["router", p.router]);
      if (p.note) rows.push(["note", p.note]);
      return { heading: `Pipe ${p.id}`, rows };
    }
    if (i.group === "obstacle") {
      rows.push(["kind", i.kind], ["index", i.index]);
      for (const [k, v] of Object.entries(i.extra || {})) rows.push([k, v]);
      return { heading: `Obstacle ${i.index}`, rows };
    }
    if (i.group === "port") return { heading: `${i.end} of ${i.pipe}`, rows: [["pipe", i.pipe]] };
    return { heading: entry.name, rows };
  }
  const fieldName = (label) => label.replace(/ /g, "-");
  function showDetails(entry) {
    const { heading, rows } = details(entry);
    const dl = el("dl", {});
    for (const [k, v] of rows) dl.append(el("dt", { text: k }), el("dd", { "data-field": fieldName(k), text: String(v ?? "–") }));
    info.replaceChildren(el("h2", { text: heading }), dl);
  }

  let selected = null, hovered = null;
  function glow(entry, on) {
    if (entry) entry.object.material.emissive.setHex(on ? 0x5a5a5a : 0x000000);
  }
  function select(entry) {
    glow(selected, false);
    selected = entry;
    glow(selected, true);
    if (entry) showDetails(entry);
    else info.replaceChildren(el("h2", { text: "Selected" }), el("div", { class: "empty", text: "Hover or click a pipe." }));
    render();
  }

  const raycaster = new THREE.Raycaster();
  function pickAt(clientX, clientY) {
    const r = canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hits = raycaster.intersectObjects(pickable.filter((o) => o.visible), false);
    if (!hits.length) return null;
    // Overlaid layouts: a later layout's sleeve wraps an earlier one's route of the same pipe where the two
    // coincide. Of that pipe's routes the ray meets just behind the first hit, the earliest layout's is meant.
    const first = hits[0].object.userData.pipetool;
    if (first.info.group !== "pipe" && first.info.group !== "tee") return first;
    const near = hits.filter((h) => h.distance < hits[0].distance + 0.5).map((h) => h.object.userData.pipetool)
      .filter((e) => e.info.group === first.info.group && e.info.pipe === first.info.pipe);
    return near.reduce((a, b) => (b.info.layout < a.info.layout ? b : a), first);
  }
  let down = null, hoverAt = null;
  canvas.addEventListener("pointerdown", (e) => { down = [e.clientX, e.clientY]; });
  canvas.addEventListener("pointerup", (e) => {
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 5) select(pickAt(e.clientX, e.clientY));
    down = null;
  });
  canvas.addEventListener("pointermove", (e) => {
    if (e.buttons) { tip.hidden = true; return; }
    if (hoverAt == null) requestAnimationFrame(() => {
      const [x, y] = hoverAt;
      hoverAt = null;
      const entry = pickAt(x, y);
      if (entry !== hovered) { if (hovered !== selected) glow(hovered, false); hovered = entry; glow(hovered, true); render(); }
      if (!entry) { tip.hidden = true; return; }
      const { heading, rows } = details(entry);
      const shown = ["system", "diameter", "length", "elbows", "installation distance", "cost", "kind"];
      if (meta.layouts.length > 1) shown.unshift("layout");
      const brief = rows.filter(([k]) => shown.includes(k)).map(([k, v]) => `${k} ${v ?? "–"}`);
      tip.textContent = [heading, ...brief].join(" · ");
      tip.hidden = false;
      const r = stage.getBoundingClientRect();
      tip.style.left = `${Math.max(0, Math.min(x - r.left + 14, r.width - tip.offsetWidth - 4))}px`;
      tip.style.top = `${Math.min(y - r.top + 14, r.height - tip.offsetHeight - 4)}px`;
    });
    hoverAt = [e.clientX, e.clientY];
  });
  canvas.addEventListener("pointerleave", () => { tip.hidden = true; if (hovered !== selected) glow(hovered, false); hovered = null; render(); });

  // For scripts and tests: the camera's view of world points, and what was drawn.
  window.pipetoolViewer = {
    meta,
    frame,
    get view() { return view; },
    // Page coordinates (CSS pixels) of Z-up points in metres, as this camera shows them.
    toScreen(points) {
      const r = canvas.getBoundingClientRect();
      return points.map((p) => {
        const v = yUp(p).project(camera);
        return [r.left + ((v.x + 1) / 2) * r.width, r.top + ((1 - v.y) / 2) * r.height, v.z];
      });
    },
    // The name of the node that a click at page coordinates (x, y) would select, or null.
    pick(x, y) {
      const entry = pickAt(x, y);
      return entry ? entry.name : null;
    },
    // Page coordinates of up to `n` of a node's vertices, as this camera shows them.
    screenPoints(name, n = 200) {
      const o = objects.find((q) => q.name === name);
      if (!o) return [];
      const pos = o.object.geometry.getAttribute("position"), r = canvas.getBoundingClientRect(), out = [];
      const step = Math.max(1, Math.floor(pos.count / n)), v = new THREE.Vector3();
      o.object.updateWorldMatrix(true, false);
      for (let i = 0; i < pos.count; i += step) {
        v.fromBufferAttribute(pos, i).applyMatrix4(o.object.matrixWorld).project(camera);
        out.push([r.left + ((v.x + 1) / 2) * r.width, r.top + ((1 - v.y) / 2) * r.height, v.z]);
      }
      return out;
    },
    nodes() {
      return objects.map((o) => {
        const box = new THREE.Box3().setFromObject(o.object);
        const idx = o.object.geometry.index;
        return { name: o.name, visible: o.object.visible, vertices: o.object.geometry.getAttribute("position").count,
          triangles: (idx ? idx.count : o.object.geometry.getAttribute("position").count) / 3,
          min: box.min.toArray(), max: box.max.toArray() };
      });
    },
  };

  const raw = atob(document.getElementById("pipetool-glb").textContent.trim());
  const bytes = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
  new GLTFLoader().parse(bytes.buffer, "", (gltf) => {
    adopt(gltf);
    const n = meta.pipes.filter((p) => p.node).length, k = meta.layouts.length;
    status.textContent = `${n} route${n === 1 ? "" : "s"} drawn` + (k > 1 ? ` from ${k} layouts` : "") +
      (failed.length ? `, ${failed.length} failed` : "");
    resize();
    frame(meta.first_view || "iso");
    requestAnimationFrame(() => requestAnimationFrame(() => { document.documentElement.dataset.ready = "true"; }));
  }, (e) => fail(`could not read the embedded model: ${e.message || e}`));
})();
