// 3D view of the Delta robot (three.js): base, the three arms and forearms, the platform, the
// commanded path and the measured trail. Every pose comes from the status message (joint angles
// q and platform position of the PLC), placed with the geometry the PLC is configured with
// (G_Config.Geo, read through the variable service): shoulder i at R·(cos φi, sin φi, 0), elbow at
// shoulder + a·(cos θi cos φi, cos θi sin φi, sin θi), platform joint at X + r·(cos φi, sin φi, 0).
// Robot frame: z down; drawn with y up.
import * as THREE from "three";

const TRAIL = 600;

function v(p) { return new THREE.Vector3(p[0], -p[2], p[1]); }

function polyline(color, n) {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(n * 3), 3));
  g.setDrawRange(0, 0);
  return new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
}

export class RobotView {
  constructor(el) {
    this.el = el;
    this.geo = { R: 0.2, a: 0.35, b: 0.8, r: 0.05, azimuth: [0, 2.0944, 4.18879] };
    this.renderer = new THREE.WebGLRenderer({ antialias: false });
    this.renderer.setPixelRatio(1);  // software WebGL on a busy host: keep the frame cheap
    this.renderer.setClearColor(0xf4f6f8);
    el.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 20);
    this.camera.position.set(0.95, 0.45, 1.15);  // from above the base, looking at the workspace
    this.camera.lookAt(0, -0.42, 0);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(1, 2, 1);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(1.2, 12, 0xaab4c0, 0xd5dbe2);
    grid.position.y = -1.0;
    this.scene.add(grid);
    this.base = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 0.02, 3), new THREE.MeshLambertMaterial({ color: 0x5b6b7d }));
    this.scene.add(this.base);
    this.platform = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 0.015, 3), new THREE.MeshLambertMaterial({ color: 0x1f6fd1 }));
    this.scene.add(this.platform);
    const arm = new THREE.LineBasicMaterial({ color: 0x263238 });
    const fore = new THREE.LineBasicMaterial({ color: 0x7b8a99 });
    this.arms = [0, 1, 2].map(() => this.segment(arm));
    this.forearms = [0, 1, 2].map(() => [this.segment(fore), this.segment(fore)]);
    this.joints = [0, 1, 2].map(() => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.012), new THREE.MeshLambertMaterial({ color: 0x263238 }));
      this.scene.add(m);
      return m;
    });
    this.cmdPath = polyline(0xe07b00, TRAIL);
    this.trail = polyline(0x1f6fd1, TRAIL);
    this.scene.add(this.cmdPath, this.trail);
    this.markers = [0xe07b00, 0x2f8f4e].map((c) => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.008), new THREE.MeshBasicMaterial({ color: c }));
      this.scene.add(m);
      return m;
    });
    this.frames = 0;
    this.resize();
    new ResizeObserver(() => this.resize()).observe(el);
    this.setGeometry(this.geo);
  }
  segment(mat) {
    const g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
    const l = new THREE.Line(g, mat);
    this.scene.add(l);
    return l;
  }
  setSeg(l, a, b) {
    const p = l.geometry.attributes.position;
    p.setXYZ(0, a.x, a.y, a.z);
    p.setXYZ(1, b.x, b.y, b.z);
    p.needsUpdate = true;
  }
  resize() {
    const w = this.el.clientWidth || 400, h = this.el.clientHeight || 300;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }
  setGeometry(g) {
    this.geo = g;
    this.base.scale.set(g.R * 1.25, 1, g.R * 1.25);
    this.platform.scale.set(g.r * 1.6, 1, g.r * 1.6);
  }
  pushLine(line, p) {
    const a = line.geometry.attributes.position;
    let n = line.geometry.drawRange.count;
    if (n >= TRAIL) {
      a.array.copyWithin(0, 3);
      n = TRAIL - 1;
    }
    const w = v(p);
    a.setXYZ(n, w.x, w.y, w.z);
    a.needsUpdate = true;
    line.geometry.setDrawRange(0, n + 1);
  }
  update(s) {
    this.dirty = true;
    if (!s.q || s.q.some((x) => x === null) || !s.pos || s.pos.some((x) => x === null)) return;
    const g = this.geo;
    const X = s.homed ? s.pos : null;
    for (let i = 0; i < 3; ++i) {
      const phi = g.azimuth[i], c = Math.cos(phi), sn = Math.sin(phi), th = s.q[i];
      const sh = [g.R * c, g.R * sn, 0];
      const el = [sh[0] + g.a * Math.cos(th) * c, sh[1] + g.a * Math.cos(th) * sn, g.a * Math.sin(th)];
      this.setSeg(this.arms[i], v(sh), v(el));
      this.joints[i].position.copy(v(el));
      if (X) {
        // the parallelogram: two rods from the elbow to the platform joint, drawn 20 mm apart
        const pj = [X[0] + g.r * c, X[1] + g.r * sn, X[2]];
        const off = [-sn * 0.02, c * 0.02, 0];
        for (const [k, sgn] of [[0, 1], [1, -1]])
          this.setSeg(this.forearms[i][k], v([el[0] + sgn * off[0], el[1] + sgn * off[1], el[2]]),
            v([pj[0] + sgn * off[0], pj[1] + sgn * off[1], pj[2]]));
      }
    }
    if (X) {
      this.platform.position.copy(v(X));
      this.pushLine(this.trail, X);
    }
    if (s.ready && s.cmd_pos && !s.cmd_pos.some((x) => x === null)) this.pushLine(this.cmdPath, s.cmd_pos);
    if (s.p1 && !s.p1.some((x) => x === null)) this.markers[0].position.copy(v(s.p1));
    if (s.p2 && !s.p2.some((x) => x === null)) this.markers[1].position.copy(v(s.p2));
  }
  render() {
    if (!this.dirty) return false;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
    ++this.frames;
    return true;
  }
}
