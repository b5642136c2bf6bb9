// web-ifc's view of an exported IFC: node webifc_mesh.js FILE.ifc prints JSON {pieces, meshed, unmeshed: [names]}
// for the pipe and cable carrier segments and fittings (IFC4) or flow segments and fittings (IFC2X3) in it.
const fs = require("fs");
const path = require("path");
const WebIFC = require(path.join(process.env.WEBIFC_DIR, "web-ifc-api-node.js"));
(async () => {
  const api = new WebIFC.IfcAPI();
  await api.Init();
  const model = api.OpenModel(new Uint8Array(fs.readFileSync(process.argv[2])));
  const classes = ["IFCPIPESEGMENT", "IFCPIPEFITTING", "IFCCABLECARRIERSEGMENT", "IFCCABLECARRIERFITTING",
                   "IFCFLOWSEGMENT", "IFCFLOWFITTING"];
  const ids = [];
  for (const c of classes) {
    if (WebIFC[c] === undefined) continue;
    const v = api.GetLineIDsWithType(model, WebIFC[c]);
    for (let i = 0; i < v.size(); i++) ids.push(v.get(i));
  }
  const meshed = new Set();
  api.StreamAllMeshes(model, (mesh) => {
    let verts = 0;
    for (let i = 0; i < mesh.geometries.size(); i++) {
      const g = api.GetGeometry(model, mesh.geometries.get(i).geometryExpressID);
      verts += g.GetVertexDataSize();
      g.delete();
    }
    if (verts > 0) meshed.add(mesh.expressID);
  });
  const unmeshed = ids.filter((id) => !meshed.has(id)).map((id) => api.GetLine(model, id).Name?.value ?? String(id));
  console.log(JSON.stringify({ pieces: ids.length, meshed: ids.length - unmeshed.length, unmeshed }));
  api.CloseModel(model);
})().catch((e) => { console.error(String(e)); process.exit(1); });
