// The 3-D view: the object and its support, the hand's links (placeHand),
// up to four translucent ghost hands (showGhosts: the planner's solutions),
// an optional path (the wrist's), and contacts with their friction cones
// (showContacts). Poses are xyz + quaternion xyzw per link, in the object
// frame (metres, z up). The session and the plan report both draw with it.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const kGhostPool = 4;

function geometryOf(mesh) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions, 3));
  geometry.setIndex(mesh.indices);
  geometry.computeVertexNormals();
  return geometry;
}

function placeLinks(meshes, poses, offset) {
  for (let l = 0; l < meshes.length; ++l) {
    const p = offset + 7 * l;
    meshes[l].position.set(poses[p], poses[p + 1], poses[p + 2]);
    meshes[l].quaternion.set(poses[p + 3], poses[p + 4], poses[p + 5], poses[p + 6]);
  }
}

export class SceneView {
  // framing: link poses (any number of hands' worth) the view must show;
  // path: xyz points drawn as a line, or null.
  constructor(container, scene, { framing, path }) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(0xf4f5f7);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(0.6, -0.4, 1.0);
    this.scene.add(sun);

    const object = new THREE.Mesh(geometryOf(scene.object),
      new THREE.MeshStandardMaterial({ color: 0xd08a3c, roughness: 0.6 }));
    this.scene.add(object);
    for (const obstacle of scene.obstacles) {
      this.scene.add(new THREE.Mesh(geometryOf(obstacle),
        new THREE.MeshStandardMaterial({ color: 0xb9b2a6, roughness: 0.9 })));
    }
    const linkGeometries = scene.links.map(geometryOf);
    const handMaterial = new THREE.MeshStandardMaterial({ color: 0x3a6ea5, roughness: 0.4, metalness: 0.2 });
    this.links = linkGeometries.map((g) => new THREE.Mesh(g, handMaterial));
    this.links.forEach((m) => this.scene.add(m));
    const ghostMaterial = new THREE.MeshStandardMaterial({
      color: 0x2fa86b, transparent: true, opacity: 0.25, depthWrite: false });
    this.ghosts = [];
    for (let k = 0; k < kGhostPool; ++k) {
      const group = new THREE.Group();
      const meshes = linkGeometries.map((g) => new THREE.Mesh(g, ghostMaterial));
      meshes.forEach((m) => group.add(m));
      group.visible = false;
      this.scene.add(group);
      this.ghosts.push({ group, meshes });
    }
    if (path) {
      const line = new THREE.BufferGeometry();
      line.setAttribute('position', new THREE.Float32BufferAttribute(path, 3));
      this.scene.add(new THREE.Line(line, new THREE.LineBasicMaterial({ color: 0x7a4fb5 })));
    }
    this.contacts = new THREE.Group();
    this.scene.add(this.contacts);

    // Framed on the object and everywhere a hand link went (each link's
    // origin padded by its own size), seen from the front, right and above.
    const box = new THREE.Box3().setFromObject(object);
    const poses = framing;
    const linkRadius = linkGeometries.map((g) => {
      g.computeBoundingSphere();
      return g.boundingSphere.center.length() + g.boundingSphere.radius;
    });
    const point = new THREE.Vector3();
    for (let p = 0; p < poses.length; p += 7) {
      const r = linkRadius[(p / 7) % linkRadius.length];
      point.set(poses[p], poses[p + 1], poses[p + 2]);
      box.expandByPoint(point.clone().addScalar(r));
      box.expandByPoint(point.clone().addScalar(-r));
    }
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(0.08, box.getBoundingSphere(new THREE.Sphere()).radius);
    const kFovDeg = 40;
    const distance = 1.05 * radius / Math.sin(THREE.MathUtils.degToRad(kFovDeg / 2));
    this.camera = new THREE.PerspectiveCamera(kFovDeg, 1, 0.005, 50);
    this.camera.up.set(0, 0, 1);
    this.camera.position.copy(centre).addScaledVector(new THREE.Vector3(1.5, -2.1, 1.1).normalize(), distance);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.addEventListener('change', () => this.render());
    this.resize(container.clientWidth, container.clientHeight);
    new ResizeObserver(() => this.resize(container.clientWidth, container.clientHeight)).observe(container);
  }

  // Replaces the contacts shown.
  showContacts(contacts) {
    // The cones' geometries and the materials are made per call: freed here.
    this.contacts.traverse((o) => {
      if (o.isMesh) {
        o.geometry.dispose();
        o.material.dispose();
      }
    });
    this.contacts.clear();
    const dot = new THREE.SphereGeometry(0.003, 12, 8);
    const red = new THREE.MeshStandardMaterial({ color: 0xc0392b });
    const coneMaterial = new THREE.MeshStandardMaterial({
      color: 0xc0392b, transparent: true, opacity: 0.3, depthWrite: false, side: THREE.DoubleSide });
    const kConeHeight = 0.02;
    for (const c of contacts) {
      const point = new THREE.Vector3(...c.position_m);
      // The data's normal points into the object; the cone opens outward,
      // toward the finger, so it shows outside the object.
      const outward = new THREE.Vector3(...c.normal).normalize().negate();
      const marker = new THREE.Mesh(dot, red);
      marker.position.copy(point);
      this.contacts.add(marker);
      // The friction cone: half-angle atan(mu) about the normal, apex at
      // the contact.
      const cone = new THREE.Mesh(
        new THREE.ConeGeometry(kConeHeight * c.friction, kConeHeight, 24, 1, true), coneMaterial);
      cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, -1, 0), outward);
      cone.position.copy(point).addScaledVector(outward, kConeHeight / 2);
      this.contacts.add(cone);
    }
    this.render();
  }

  resize(width, height) {
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  placeHand(poses, offset = 0) {
    placeLinks(this.links, poses, offset);
    this.render();
  }

  // ghosts: up to four [poses, offset] pairs; the rest are hidden.
  showGhosts(ghosts) {
    this.ghosts.forEach((ghost, k) => {
      ghost.group.visible = k < ghosts.length;
      if (ghost.group.visible) placeLinks(ghost.meshes, ghosts[k][0], ghosts[k][1]);
    });
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  handScreenBox() {
    const canvas = this.renderer.domElement;
    const box = new THREE.Box2();
    const world = new THREE.Box3();
    for (const link of this.links) {
      world.setFromObject(link);
      for (let corner = 0; corner < 8; ++corner) {
        const p = new THREE.Vector3(corner & 1 ? world.max.x : world.min.x,
          corner & 2 ? world.max.y : world.min.y, corner & 4 ? world.max.z : world.min.z).project(this.camera);
        box.expandByPoint(new THREE.Vector2((p.x + 1) / 2 * canvas.width, (1 - p.y) / 2 * canvas.height));
      }
    }
    return { x0: box.min.x, y0: box.min.y, x1: box.max.x, y1: box.max.y, width: canvas.width, height: canvas.height };
  }

  // The rendered canvas in grey levels, rows from the top.
  greyPixels() {
    const gl = this.renderer.getContext();
    const { width, height } = this.renderer.domElement;
    const rgba = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
    const grey = new Float32Array(width * height);
    for (let y = 0; y < height; ++y) {
      const row = (height - 1 - y) * width;  // WebGL's rows start at the bottom
      for (let x = 0; x < width; ++x) {
        const i = 4 * (row + x);
        grey[y * width + x] = (rgba[i] + rgba[i + 1] + rgba[i + 2]) / 3;
      }
    }
    return { width, height, grey };
  }

  // The grey-level variance of the whole canvas (0: blank).
  canvasVariance() {
    const { grey } = this.greyPixels();
    let sum = 0;
    let sumSquares = 0;
    for (const g of grey) {
      sum += g;
      sumSquares += g * g;
    }
    return sumSquares / grey.length - (sum / grey.length) ** 2;
  }

  // Grey levels inside a rectangle of canvas pixels (top-left origin).
  regionGrey({ x0, y0, x1, y1 }) {
    const { width, height, grey } = this.greyPixels();
    const out = [];
    for (let y = Math.max(0, Math.floor(y0)); y < Math.min(height, Math.ceil(y1)); ++y) {
      for (let x = Math.max(0, Math.floor(x0)); x < Math.min(width, Math.ceil(x1)); ++x) {
        out.push(Math.round(grey[y * width + x]));
      }
    }
    return out;
  }
}
