// Shared by the checks: message definitions from @foxglove/rosmsg-msgs-common and the plain
// form of decoded messages.
"use strict";
const common = require("@foxglove/rosmsg-msgs-common");

// The definitions of a type and of every type it uses, root first (the npm packages' form).
function definitions(distro, rosType) {
  const defs = common[distro];
  const order = [];
  const visit = (name) => {
    if (order.some((d) => d.name === name)) return;
    const d = defs[name];
    if (!d) throw new Error(`${distro} has no ${name}`);
    order.push(d);
    for (const f of d.definitions) if (f.isComplex && !f.isConstant) visit(f.type);
  };
  visit(rosType.replace("/msg/", "/"));
  return order;
}

// Typed arrays (the decoders' form of numeric arrays) as plain arrays; everything else as is.
function plain(v) {
  if (ArrayBuffer.isView(v)) return Array.from(v);
  if (Array.isArray(v)) return v.map(plain);
  if (v && typeof v === "object") return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, plain(x)]));
  return v;
}

module.exports = { common, definitions, plain };
