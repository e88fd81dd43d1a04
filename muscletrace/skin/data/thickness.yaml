# Soft-tissue thickness of the skin by region (METHOD.md §3; the skin issue).
#
# The skin sits `body.skin.thickness` (default 6 mm) times a regional `factor` above the nearest
# muscle or bone. Each region is an ellipsoid in the bone-local frame of a skeleton `node`
# (metres, origin at the node's pivot, axes parallel to the world at zero pose; +Y up, the body
# faces +Z, its left is +X). Inside the ellipsoid the factor applies fully; it fades to 1 at
# `fade` times the radii (default 1.6). Where regions overlap, the largest thickening and the
# largest thinning win. Right-side regions (names ending `_r`) are mirrored to the left.
default: 1.0
regions:
  - {name: face, node: head, centre: [0.0, 0.0, 0.085], radii: [0.055, 0.05, 0.045], factor: 1.9}
  - {name: cheek_r, node: head, centre: [-0.045, 0.01, 0.06], radii: [0.025, 0.03, 0.03], factor: 2.2}
  - {name: crown, node: head, centre: [0.0, 0.12, 0.0], radii: [0.07, 0.04, 0.09], factor: 0.6}
  - {name: neck, node: neck, centre: [0.0, 0.06, 0.0], radii: [0.05, 0.06, 0.05], factor: 1.5}
  - {name: abdomen, node: lumbar, centre: [0.0, 0.02, 0.15], radii: [0.11, 0.09, 0.07], factor: 2.5}
  - {name: flank_r, node: lumbar, centre: [-0.12, 0.0, 0.03], radii: [0.04, 0.07, 0.08], factor: 1.8}
  - {name: buttock_r, node: pelvis, centre: [-0.08, -0.12, -0.11], radii: [0.07, 0.08, 0.05], factor: 2.5}
  - {name: thigh_r, node: hip_r, centre: [0.0, -0.17, 0.0], radii: [0.07, 0.14, 0.07], factor: 1.4}
  - {name: shin_r, node: knee_r, centre: [0.0, -0.22, 0.035], radii: [0.025, 0.15, 0.025], factor: 0.5}
  - {name: kneecap_r, node: knee_r, centre: [0.0, 0.01, 0.05], radii: [0.035, 0.035, 0.025], factor: 0.7}
  - {name: elbow_r, node: elbow_r, centre: [0.0, 0.0, -0.035], radii: [0.025, 0.03, 0.02], factor: 0.6}
  - {name: hand_r, node: wrist_r, centre: [0.03, -0.09, 0.01], radii: [0.05, 0.08, 0.05], factor: 0.5}
  - {name: foot_top_r, node: ankle_r, centre: [0.0, -0.02, 0.1], radii: [0.05, 0.035, 0.1], factor: 0.6}
  - {name: heel_r, node: ankle_r, centre: [0.0, -0.08, -0.01], radii: [0.035, 0.025, 0.045], factor: 1.6}

# Soft-tissue fillers of the rest skin: volumes that are neither muscle nor bone but that the skin
# drapes over (the thoracic and abdominal organs, the throat). A `hull` filler is the convex hull
# of bone vertices (optionally only those `above`/`below` a bone-local height); an `ellipsoid`
# filler is given like a region. Fillers only shape the rest skin: per frame the skin keeps, vertex
# by vertex, the distance to the nearest muscle or bone that it had at rest.
fillers:
  - {name: thorax, hull: [{bone: rib_cage}, {bone: thoracic_spine}]}
  - name: abdomen
    hull: [{bone: rib_cage, below: 0.0}, {bone: lumbar_spine}, {bone: pelvis, above: -0.01}]
  - {name: throat, node: neck, centre: [0.0, 0.07, 0.025], radii: [0.035, 0.07, 0.035]}
