# Bone meshes of the default body (adult man, 1.75 m) at zero pose, and the landmarks that muscles
# attach to. Read by muscletrace/body/bones.py.
#
# Coordinates: metres, +Y up, the character faces +Z, its left is +X (METHOD.md section 2). Every
# bone rides on one skeleton `node` (skeleton.yaml) and is given in that node's bone-local frame:
# origin at the node's pivot (the joint centre), axes parallel to the world axes at zero pose. Only
# right-side (`_r`) and central bones are listed; left bones are their mirror images (x -> -x).
#
# A bone is a list of `parts`, united into one closed mesh (`op: subtract` parts are cut away after
# the union; `mirror: true` also adds the part's x -> -x copy, for central bones). Part kinds:
#   tube:      generalised cylinder along a smooth curve through `path` (K points);
#              `radius`: one number, [a, b], or one of those per point (a list of two numbers is
#              always one [a, b]) giving the semi-axes of the section:
#              a along `width`, b across it; `width`: direction of a, one vector or one per point
#              (projected perpendicular to the path); `bend`: metres the section's edges bow toward
#              tangent x width (curved plates); `power`: super-ellipse exponent of the section
#              (2 = ellipse); `cap`: length of the rounded ends, one number or [start, end]
#              (default: the smaller semi-axis; 0 = flat); `closed: true` makes a ring.
#   ellipsoid: `centre` (or `centres`, one copy each), `radii` [x, y, z], `rotate` [deg about x, y,
#              z], `power`: [around, vertical] superquadric exponents (2 = ellipsoid, larger =
#              boxier).
#   vertebra:  `centre` and `body` [rx, ry, rz] of the vertebral body, `tilt` (deg about x), `canal`
#              [rx, rz] of the vertebral foramen, `arch` [height, thickness] of the neural arch,
#              `spinous` tip and right `transverse` tip (points), optional `spinous_radius`
#              [[a, b] base, [a, b] tip], `transverse_radius` [a, b], `articular` radii. A named
#              vertebra adds the landmark `<name>_spinous` at its spinous tip.
#   digit:     a ray of the hand or foot: `base` point, `direction`, `palmar` (the side it curls
#              toward), `lengths` of the bones from proximal to distal, `flexion` (deg, at the
#              proximal end of each bone, relative to the bone before), `radius` [base, shaft,
#              head] per bone, `flatness` (palmar-dorsal / side-to-side), `gap` between bones,
#              `nodes`: optional skeleton node per bone (null: the bone's node), so the fingers
#              curl with the wrist's `grip`; each node's pivot must sit at the centre of the
#              rounded head of the bone before (the first bone's: its own rounded base).
# Any part may set `edge` (target edge length, m); `resolution.edge` is the default.
#
# `landmarks` are named points on (or within a few mm of) the bone surface, in the same bone-local
# frame; they are addressed as `<bone>.<landmark>`. Left-side twins are mirrored automatically
# (`humerus_l.greater_tubercle`); sided landmarks of central bones end in `_r` and get an `_l` twin.
#
# The shapes follow adult male dimensions fitted to the joint centres of skeleton.yaml: humerus
# 0.356 m from the top of the head to the trochlea (the shoulder and elbow pivots are 0.32 m
# apart), mid-shaft radius 11 mm; femur 0.47 m head to condyles, shaft radius 13 mm; tibia
# 0.39 m; foot 0.26 m; skull 0.20 m long and 0.14 m wide. Each bone sets `edge`, the target edge
# length of its mesh (finer for the arm, which is seen in close-ups).

resolution:
  edge: 0.003

bones:
  # Cranium (egg-shaped vault, wide skull base, face with orbits, nasal aperture, cheekbones
  # and zygomatic arches, upper tooth row), mastoid processes, occipital condyles resting on the atlas.
  skull:
    node: head
    edge: 0.0045
    parts:
      - name: vault
        tube:
          path: [[0, 0.0705, 0.032], [0, 0.072, 0.01], [0, 0.071, -0.012]]
          radius: [[0.0665, 0.069], [0.07, 0.07], [0.071, 0.0695]]
          width: [1, 0, 0]
          cap: [0.074, 0.079]
      - name: skull_base
        ellipsoid:
          centre: [0, 0.023, -0.008]
          radii: [0.06, 0.0225, 0.046]
          power: [2.6, 2]
      - name: occiput_lower
        ellipsoid:
          centre: [0, 0.029, -0.054]
          radii: [0.046, 0.024, 0.03]
      - name: inion
        ellipsoid:
          centre: [0, 0.029, -0.0845]
          radii: [0.011, 0.0055, 0.006]
      - name: nuchal_torus
        ellipsoid:
          centre: [0, 0.031, -0.077]
          radii: [0.04, 0.006, 0.01]
      - name: mastoid
        mirror: true
        ellipsoid:
          centre: [-0.052, -0.006, -0.02]
          radii: [0.0075, 0.012, 0.009]
          rotate: [15, 0, 0]
      - name: occipital_condyle
        mirror: true
        ellipsoid:
          centre: [-0.0135, 0.0025, -0.006]
          radii: [0.0055, 0.0045, 0.0105]
          rotate: [0, -22, 0]
      - name: foramen_magnum
        op: subtract
        ellipsoid:
          centre: [0, 0.001, -0.02]
          radii: [0.0145, 0.01, 0.0185]
      - name: face
        tube:
          path: [[0, 0.055, 0.078], [0, 0.028, 0.08], [0, 0, 0.079], [0, -0.022, 0.078], [0, -0.037, 0.0775]]
          radius: [[0.05, 0.0345], [0.05, 0.0355], [0.044, 0.0345], [0.0345, 0.031], [0.03, 0.027]]
          width: [1, 0, 0]
          bend: [-0.016, -0.018, -0.014, -0.008, -0.005]
          power: 2.4
          cap: [0.004, 0.006]
      - name: zygomatic
        mirror: true
        ellipsoid:
          centre: [-0.0455, 0.011, 0.08]
          radii: [0.008, 0.012, 0.0105]
          rotate: [0, 30, 0]
      - name: zygomatic_arch
        mirror: true
        tube:
          path: [[-0.0545, 0.008, 0.072], [-0.063, 0.0065, 0.046], [-0.0655, 0.0075, 0.024], [-0.052, 0.014, -0.002]]
          radius: [[0.0055, 0.0025], [0.0048, 0.0025], [0.0045, 0.0025], [0.006, 0.003]]
          width: [0, 1, 0]
      - name: glabella
        ellipsoid:
          centre: [0, 0.0455, 0.1035]
          radii: [0.02, 0.009, 0.006]
      - name: nasal_bones
        tube:
          path: [[0, 0.039, 0.105], [0, 0.026, 0.1095], [0, 0.013, 0.1145]]
          radius: [[0.0058, 0.0028], [0.0055, 0.0028], [0.005, 0.0024]]
          width: [1, 0, 0]
          bend: [-0.001, -0.002, -0.0025]
      - name: orbit
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.0335, 0.0315, 0.1085]
          radii: [0.0178, 0.0168, 0.0305]
          rotate: [0, -12, 0]
      - name: nasal_aperture
        op: subtract
        ellipsoid:
          centre: [0, -0.005, 0.1105]
          radii: [0.0105, 0.0165, 0.0165]
      - name: temporal_fossa
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.079, 0.035, 0.05]
          radii: [0.022, 0.026, 0.024]
      - name: external_acoustic_meatus
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.0625, 0.012, 0.003]
          radii: [0.009, 0.0048, 0.0048]
      - name: upper_teeth
        mirror: true
        ellipsoid:
          centres: [[-0.0042, -0.0495, 0.1005], [-0.012, -0.0495, 0.098], [-0.0185, -0.0495, 0.0935], [-0.023, -0.0495, 0.087], [-0.0258, -0.0495, 0.0795], [-0.0278, -0.0495, 0.0715], [-0.029, -0.0495, 0.062], [-0.0294, -0.0495, 0.053]]
          radii: [0.0036, 0.0056, 0.004]
    landmarks:
      mastoid: [-0.0545, -0.0173, -0.0208]
      mastoid_r: [-0.0545, -0.0173, -0.0208]
      occipital_protuberance: [0, 0.0291, -0.0908]
      superior_nuchal_line_lat: [-0.0383, 0.031, -0.0771]
      superior_nuchal_line_lat_r: [-0.0383, 0.031, -0.0771]

  # Lower jaw: U-shaped body with chin, rami with condyles and coronoid processes,
  # lower tooth row.
  mandible:
    node: head
    edge: 0.0048
    parts:
      - name: body
        mirror: true
        tube:
          path: [[-0.0495, -0.068, 0.014], [-0.0465, -0.069, 0.038], [-0.039, -0.071, 0.064], [-0.026, -0.073, 0.084], [-0.011, -0.075, 0.095], [0, -0.075, 0.097]]
          radius: [[0.011, 0.005], [0.0125, 0.0053], [0.0135, 0.0056], [0.0145, 0.006], [0.0155, 0.0062], [0.0155, 0.0062]]
          width: [0, 1, 0]
          cap: [null, 0.004]
      - name: mental_protuberance
        ellipsoid:
          centre: [0, -0.0835, 0.0975]
          radii: [0.012, 0.0075, 0.005]
      - name: ramus
        mirror: true
        tube:
          path: [[-0.0495, -0.073, 0.009], [-0.0505, -0.05, 0.011], [-0.051, -0.031, 0.014]]
          radius: [[0.0105, 0.004], [0.013, 0.0035], [0.014, 0.0033]]
          width: [0, 0, 1]
          cap: [null, 0.006]
      - name: condylar_process
        mirror: true
        tube:
          path: [[-0.051, -0.033, 0.0045], [-0.0513, -0.015, 0.004], [-0.0518, -0.001, 0.005]]
          radius: [[0.0055, 0.0038], [0.0042, 0.0036], [0.0045, 0.004]]
          width: [0, 0, 1]
      - name: condyle
        mirror: true
        ellipsoid:
          centre: [-0.052, 0.003, 0.0055]
          radii: [0.0095, 0.0048, 0.005]
          rotate: [0, 12, 0]
      - name: coronoid_process
        mirror: true
        tube:
          path: [[-0.0495, -0.033, 0.0215], [-0.0475, -0.01, 0.0265], [-0.0462, 0.005, 0.0295]]
          radius: [[0.007, 0.0032], [0.0042, 0.0027], [0.002, 0.002]]
          width: [0, 0, 1]
      - name: lower_teeth
        mirror: true
        ellipsoid:
          centres: [[-0.0041, -0.0595, 0.098], [-0.0116, -0.0595, 0.0955], [-0.0179, -0.0595, 0.091], [-0.0223, -0.0595, 0.0845], [-0.025, -0.0595, 0.077], [-0.027, -0.0595, 0.069], [-0.0281, -0.0595, 0.0595], [-0.0285, -0.0595, 0.0505]]
          radii: [0.0034, 0.0052, 0.0038]
    landmarks:
      chin: [0, -0.086, 0.1025]
      angle_r: [-0.0525, -0.0759, 0.0083]
      coronoid_r: [-0.046, 0.0063, 0.0313]

  # C1 (atlas) ring and lateral masses, C2 (axis) with the dens, C3-C7.
  cervical_spine:
    node: neck
    edge: 0.0055
    parts:
      - name: atlas_ring
        tube:
          path: [[0.021, 0.119, 0.015], [0.015, 0.119, 0.038], [0, 0.1195, 0.043], [-0.015, 0.119, 0.038], [-0.021, 0.119, 0.015], [-0.016, 0.119, -0.005], [0, 0.118, -0.012], [0.016, 0.119, -0.005]]
          radius: [[0.0045, 0.0028], [0.0045, 0.0028], [0.0045, 0.0028], [0.0045, 0.0028], [0.0045, 0.0028], [0.0045, 0.0028], [0.0045, 0.0028], [0.0045, 0.0028]]
          closed: true
      - name: atlas_lateral_mass
        mirror: true
        ellipsoid:
          centre: [-0.0175, 0.1205, 0.024]
          radii: [0.007, 0.0055, 0.0095]
      - name: atlas_transverse
        mirror: true
        tube:
          path: [[-0.022, 0.12, 0.024], [-0.034, 0.119, 0.024]]
          radius: [[0.0035, 0.003], [0.004, 0.0032]]
          width: [0, 1, 0]
      - name: atlas_posterior_tubercle
        ellipsoid:
          centre: [0, 0.118, -0.014]
          radii: [0.004, 0.0045, 0.003]
      - name: dens
        ellipsoid:
          centre: [0, 0.116, 0.0325]
          radii: [0.0048, 0.009, 0.005]
      - vertebra:
          name: c2
          centre: [0, 0.103, 0.029]
          body: [0.0085, 0.0075, 0.0078]
          tilt: 9.2602
          canal: [0.0105, 0.0068]
          arch: [0.0042, 0.0026]
          spinous: [0, 0.099, -0.0248]
          spinous_radius: [[0.0042, 0.0028], [0.005, 0.0032]]
          transverse: [-0.024, 0.102, 0.025]
          transverse_radius: [0.0032, 0.0028]
          articular: [0.0035, 0.0035, 0.0045]
      - vertebra:
          name: c3
          centre: [0, 0.0846, 0.026]
          body: [0.0092, 0.0063, 0.0077]
          tilt: 10.77
          canal: [0.0105, 0.0068]
          arch: [0.0042, 0.0026]
          spinous: [0, 0.0786, -0.0177]
          spinous_radius: [[0.0042, 0.0028], [0.004, 0.0032]]
          transverse: [-0.024, 0.0836, 0.022]
          transverse_radius: [0.0032, 0.0028]
          articular: [0.0035, 0.0035, 0.0045]
      - vertebra:
          name: c4
          centre: [0, 0.0662, 0.022]
          body: [0.0099, 0.0064, 0.008]
          tilt: 13.7428
          canal: [0.0105, 0.0068]
          arch: [0.0042, 0.0026]
          spinous: [0, 0.0592, -0.023]
          spinous_radius: [[0.0042, 0.0028], [0.004, 0.0032]]
          transverse: [-0.024, 0.0652, 0.018]
          transverse_radius: [0.0032, 0.0028]
          articular: [0.0035, 0.0035, 0.0045]
      - vertebra:
          name: c5
          centre: [0, 0.0478, 0.017]
          body: [0.0106, 0.0065, 0.0082]
          tilt: 16.6421
          canal: [0.0105, 0.0068]
          arch: [0.0042, 0.0026]
          spinous: [0, 0.0398, -0.0302]
          spinous_radius: [[0.0042, 0.0028], [0.004, 0.0032]]
          transverse: [-0.024, 0.0468, 0.013]
          transverse_radius: [0.0032, 0.0028]
          articular: [0.0035, 0.0035, 0.0045]
      - vertebra:
          name: c6
          centre: [0, 0.0294, 0.011]
          body: [0.0113, 0.0066, 0.0085]
          tilt: 19.4563
          canal: [0.0105, 0.0068]
          arch: [0.0042, 0.0026]
          spinous: [0, 0.0184, -0.0435]
          spinous_radius: [[0.0042, 0.0028], [0.004, 0.0032]]
          transverse: [-0.024, 0.0284, 0.007]
          transverse_radius: [0.0032, 0.0028]
          articular: [0.0035, 0.0035, 0.0045]
      - vertebra:
          name: c7
          centre: [0, 0.011, 0.004]
          body: [0.012, 0.0067, 0.0087]
          tilt: 20.6032
          canal: [0.0105, 0.0068]
          arch: [0.0042, 0.0026]
          spinous: [0, -0.004, -0.0667]
          spinous_radius: [[0.0042, 0.0028], [0.005, 0.0032]]
          transverse: [-0.03, 0.01, 0]
          transverse_radius: [0.0032, 0.0028]
          articular: [0.0035, 0.0035, 0.0045]

  # T1-T12: vertebral bodies with disc gaps, neural arches, spinous and
  # transverse processes (the ribs articulate with the transverse process tips).
  thoracic_spine:
    node: thorax
    edge: 0.006
    parts:
      - vertebra:
          name: t1
          centre: [0, 0.2645, 0.006]
          body: [0.0125, 0.0076, 0.0092]
          tilt: 19.6713
          canal: [0.0078, 0.0074]
          arch: [0.0056, 0.003]
          spinous: [0, 0.2505, -0.0592]
          spinous_radius: [[0.0052, 0.0028], [0.0045, 0.003]]
          transverse: [-0.036, 0.2665, -0.0206]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t2
          centre: [0, 0.244, -0.001]
          body: [0.0132, 0.0079, 0.0097]
          tilt: 17.4257
          canal: [0.0078, 0.0074]
          arch: [0.0057, 0.003]
          spinous: [0, 0.2204, -0.0663]
          spinous_radius: [[0.0054, 0.0028], [0.0045, 0.003]]
          transverse: [-0.035, 0.246, -0.0282]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t3
          centre: [0, 0.2231, -0.007]
          body: [0.0139, 0.0081, 0.0102]
          tilt: 13.2658
          canal: [0.0078, 0.0074]
          arch: [0.0058, 0.003]
          spinous: [0, 0.1946, -0.0724]
          spinous_radius: [[0.0056, 0.0028], [0.0045, 0.003]]
          transverse: [-0.034, 0.2251, -0.0348]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t4
          centre: [0, 0.2016, -0.011]
          body: [0.0145, 0.0084, 0.0106]
          tilt: 9.1594
          canal: [0.0078, 0.0074]
          arch: [0.0059, 0.003]
          spinous: [0, 0.1696, -0.0766]
          spinous_radius: [[0.0057, 0.0028], [0.0045, 0.003]]
          transverse: [-0.033, 0.2036, -0.0394]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t5
          centre: [0, 0.1797, -0.014]
          body: [0.0152, 0.0087, 0.0111]
          tilt: 6.4234
          canal: [0.0078, 0.0074]
          arch: [0.006, 0.003]
          spinous: [0, 0.1458, -0.0797]
          spinous_radius: [[0.0059, 0.0028], [0.0045, 0.003]]
          transverse: [-0.032, 0.1817, -0.043]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t6
          centre: [0, 0.1572, -0.016]
          body: [0.0159, 0.009, 0.0116]
          tilt: 2.5219
          canal: [0.0078, 0.0074]
          arch: [0.0061, 0.003]
          spinous: [0, 0.1236, -0.0818]
          spinous_radius: [[0.0061, 0.0028], [0.0045, 0.003]]
          transverse: [-0.031, 0.1592, -0.0456]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t7
          centre: [0, 0.1343, -0.016]
          body: [0.0166, 0.0092, 0.0121]
          tilt: -1.2344
          canal: [0.0078, 0.0074]
          arch: [0.0061, 0.003]
          spinous: [0, 0.1028, -0.0819]
          spinous_radius: [[0.0063, 0.0028], [0.0045, 0.003]]
          transverse: [-0.03, 0.1363, -0.0462]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t8
          centre: [0, 0.1108, -0.015]
          body: [0.0173, 0.0095, 0.0126]
          tilt: -3.621
          canal: [0.0078, 0.0074]
          arch: [0.0062, 0.003]
          spinous: [0, 0.0832, -0.081]
          spinous_radius: [[0.0065, 0.0028], [0.0045, 0.003]]
          transverse: [-0.029, 0.1128, -0.0458]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t9
          centre: [0, 0.0869, -0.013]
          body: [0.018, 0.0098, 0.0131]
          tilt: -5.8976
          canal: [0.0078, 0.0074]
          arch: [0.0063, 0.003]
          spinous: [0, 0.0643, -0.0791]
          spinous_radius: [[0.0067, 0.0028], [0.0045, 0.003]]
          transverse: [-0.028, 0.0889, -0.0444]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t10
          centre: [0, 0.0624, -0.01]
          body: [0.0186, 0.0101, 0.0135]
          tilt: -6.9248
          canal: [0.0078, 0.0074]
          arch: [0.0064, 0.003]
          spinous: [0, 0.0484, -0.0763]
          spinous_radius: [[0.0068, 0.0028], [0.0045, 0.003]]
          transverse: [-0.027, 0.0644, -0.042]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t11
          centre: [0, 0.0374, -0.007]
          body: [0.0193, 0.0103, 0.014]
          tilt: -7.9071
          canal: [0.0078, 0.0074]
          arch: [0.0065, 0.003]
          spinous: [0, 0.0254, -0.0734]
          spinous_radius: [[0.007, 0.0028], [0.0045, 0.003]]
          transverse: [-0.024, 0.0384, -0.035]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]
      - vertebra:
          name: t12
          centre: [0, 0.012, -0.003]
          body: [0.02, 0.0106, 0.0145]
          tilt: -9.3856
          canal: [0.0078, 0.0074]
          arch: [0.0066, 0.003]
          spinous: [0, 0.002, -0.0695]
          spinous_radius: [[0.0072, 0.0028], [0.0045, 0.003]]
          transverse: [-0.024, 0.013, -0.031]
          transverse_radius: [0.0045, 0.0038]
          articular: [0.0035, 0.0045, 0.0045]

  # L1-L5: large vertebral bodies, thick discs, hatchet-shaped spinous processes.
  lumbar_spine:
    node: lumbar
    edge: 0.0056
    parts:
      - vertebra:
          name: l1
          centre: [0, 0.153, -0.008]
          body: [0.021, 0.0125, 0.0155]
          tilt: -12.6651
          canal: [0.0105, 0.0078]
          arch: [0.0085, 0.0036]
          spinous: [0, 0.149, -0.0735]
          spinous_radius: [[0.0095, 0.0032], [0.0085, 0.0038]]
          transverse: [-0.04, 0.153, -0.026]
          transverse_radius: [0.0045, 0.003]
          articular: [0.004, 0.007, 0.0055]
      - vertebra:
          name: l2
          centre: [0, 0.1197, 0.001]
          body: [0.022, 0.0125, 0.0159]
          tilt: -13.4892
          canal: [0.0105, 0.0078]
          arch: [0.0085, 0.0036]
          spinous: [0, 0.1157, -0.0639]
          spinous_radius: [[0.0095, 0.0032], [0.0085, 0.0038]]
          transverse: [-0.0452, 0.1197, -0.016]
          transverse_radius: [0.0045, 0.003]
          articular: [0.004, 0.007, 0.0055]
      - vertebra:
          name: l3
          centre: [0, 0.0863, 0.008]
          body: [0.023, 0.0125, 0.0163]
          tilt: -8.5266
          canal: [0.0105, 0.0078]
          arch: [0.0085, 0.0036]
          spinous: [0, 0.0823, -0.0563]
          spinous_radius: [[0.0095, 0.0032], [0.0085, 0.0038]]
          transverse: [-0.0479, 0.0863, -0.008]
          transverse_radius: [0.0045, 0.003]
          articular: [0.004, 0.007, 0.0055]
      - vertebra:
          name: l4
          centre: [0, 0.053, 0.011]
          body: [0.024, 0.0125, 0.0166]
          tilt: 0
          canal: [0.0105, 0.0078]
          arch: [0.0085, 0.0036]
          spinous: [0, 0.049, -0.0526]
          spinous_radius: [[0.0095, 0.0032], [0.0085, 0.0038]]
          transverse: [-0.0468, 0.053, -0.004]
          transverse_radius: [0.0045, 0.003]
          articular: [0.004, 0.007, 0.0055]
      - vertebra:
          name: l5
          centre: [0, 0.0197, 0.008]
          body: [0.025, 0.0125, 0.017]
          tilt: 5.1479
          canal: [0.0105, 0.0078]
          arch: [0.0085, 0.0036]
          spinous: [0, 0.0157, -0.055]
          spinous_radius: [[0.0095, 0.0032], [0.0085, 0.0038]]
          transverse: [-0.0425, 0.0197, -0.006]
          transverse_radius: [0.0045, 0.003]
          articular: [0.004, 0.007, 0.0055]
    landmarks:
      thoracolumbar_fascia: [0, 0.0823, -0.0603]

  # 12 rib pairs (flat curved bars from the vertebrae round to the front), costal
  # cartilages 1-10 (8-10 join the cartilage above, 11-12 float), sternum: manubrium, body, xiphoid.
  rib_cage:
    node: thorax
    edge: 0.0066
    parts:
      - name: rib1
        mirror: true
        tube:
          path: [[-0.0165, 0.2675, 0.0032], [-0.034, 0.2625, -0.0131], [-0.0316, 0.2575, -0.02], [-0.0429, 0.2546, -0.0057], [-0.051, 0.2501, 0.0123], [-0.0554, 0.2448, 0.0327], [-0.0556, 0.2387, 0.054], [-0.0517, 0.2321, 0.0746], [-0.044, 0.225, 0.093]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0055, 0.0032], [0.0055, 0.0032], [0.0055, 0.0032], [0.0055, 0.0032], [0.0055, 0.0032], [0.0055, 0.0032], [0.0049, 0.004]]
          width: [[0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 1, 0]]
      - name: rib2
        mirror: true
        tube:
          path: [[-0.0172, 0.247, -0.0039], [-0.033, 0.242, -0.0207], [-0.0334, 0.237, -0.035], [-0.0555, 0.2327, -0.0187], [-0.0717, 0.2259, 0.0047], [-0.0806, 0.2178, 0.0327], [-0.0812, 0.2087, 0.0624], [-0.0734, 0.1987, 0.0909], [-0.058, 0.188, 0.115]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0056, 0.0035]]
          width: [0, 1, 0]
      - name: rib3
        mirror: true
        tube:
          path: [[-0.0179, 0.2261, -0.01], [-0.032, 0.2211, -0.0273], [-0.04, 0.2161, -0.047], [-0.0665, 0.2102, -0.0281], [-0.086, 0.2011, -0.001], [-0.0965, 0.1902, 0.0314], [-0.0969, 0.1779, 0.0658], [-0.087, 0.1644, 0.0985], [-0.068, 0.15, 0.126]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib4
        mirror: true
        tube:
          path: [[-0.0185, 0.2046, -0.0142], [-0.031, 0.1996, -0.0319], [-0.0449, 0.1946, -0.051], [-0.0744, 0.1874, -0.0312], [-0.0962, 0.1763, -0.0028], [-0.1081, 0.163, 0.0311], [-0.109, 0.148, 0.0672], [-0.0985, 0.1316, 0.1017], [-0.078, 0.114, 0.131]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib5
        mirror: true
        tube:
          path: [[-0.0192, 0.1827, -0.0173], [-0.03, 0.1777, -0.0355], [-0.0489, 0.1727, -0.054], [-0.0806, 0.1642, -0.034], [-0.1043, 0.1512, -0.0055], [-0.1176, 0.1355, 0.0288], [-0.1192, 0.1179, 0.0653], [-0.109, 0.0987, 0.1006], [-0.088, 0.078, 0.131]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib6
        mirror: true
        tube:
          path: [[-0.0199, 0.1602, -0.0195], [-0.029, 0.1552, -0.0381], [-0.0522, 0.1502, -0.056], [-0.0854, 0.1404, -0.0366], [-0.1104, 0.1252, -0.0089], [-0.1249, 0.107, 0.0243], [-0.1275, 0.0865, 0.06], [-0.1179, 0.064, 0.0946], [-0.097, 0.04, 0.125]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib7
        mirror: true
        tube:
          path: [[-0.0206, 0.1373, -0.0196], [-0.028, 0.1323, -0.0387], [-0.0546, 0.1273, -0.056], [-0.0885, 0.1163, -0.0378], [-0.1144, 0.0993, -0.012], [-0.13, 0.0789, 0.0191], [-0.1338, 0.056, 0.0526], [-0.1256, 0.0309, 0.0856], [-0.106, 0.004, 0.115]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib8
        mirror: true
        tube:
          path: [[-0.0213, 0.1138, -0.0188], [-0.027, 0.1088, -0.0383], [-0.0563, 0.1038, -0.055], [-0.0901, 0.0919, -0.0385], [-0.1164, 0.0734, -0.0153], [-0.1328, 0.0513, 0.0127], [-0.138, 0.0264, 0.0431], [-0.1315, -0.0008, 0.0734], [-0.114, -0.03, 0.101]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib9
        mirror: true
        tube:
          path: [[-0.022, 0.0899, -0.0169], [-0.026, 0.0849, -0.0369], [-0.0567, 0.0799, -0.053], [-0.0895, 0.0676, -0.0388], [-0.1154, 0.0486, -0.0188], [-0.1323, 0.0258, 0.0052], [-0.1389, 0.0001, 0.0316], [-0.1347, -0.0279, 0.0582], [-0.12, -0.058, 0.083]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib10
        mirror: true
        tube:
          path: [[-0.0226, 0.0654, -0.0141], [-0.025, 0.0604, -0.0345], [-0.0559, 0.0554, -0.05], [-0.0867, 0.0432, -0.0383], [-0.1114, 0.0242, -0.022], [-0.1284, 0.0015, -0.0023], [-0.1364, -0.0241, 0.0194], [-0.1349, -0.052, 0.0417], [-0.124, -0.082, 0.063]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0068, 0.0028], [0.0061, 0.0035]]
          width: [0, 1, 0]
      - name: rib11
        mirror: true
        tube:
          path: [[-0.0233, 0.0404, -0.0112], [-0.035, 0.0354, -0.027], [-0.0522, 0.0304, -0.047], [-0.0812, 0.0204, -0.0403], [-0.1044, 0.0049, -0.0309], [-0.1202, -0.0137, -0.0196], [-0.1276, -0.0346, -0.0071], [-0.1259, -0.0575, 0.0056], [-0.122, -0.082, 0.025]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0062, 0.0028], [0.0028, 0.0022]]
          width: [0, 1, 0]
      - name: rib12
        mirror: true
        tube:
          path: [[-0.024, 0.015, -0.0073], [-0.035, 0.01, -0.023], [-0.044, 0.005, -0.043], [-0.059, -0.0003, -0.0377], [-0.0726, -0.0086, -0.0309], [-0.0843, -0.0185, -0.0228], [-0.0939, -0.0297, -0.0137], [-0.1011, -0.0419, -0.0036], [-0.096, -0.055, -0.009]]
          radius: [[0.0042, 0.004], [0.0045, 0.0035], [0.0055, 0.0028], [0.0055, 0.0028], [0.0055, 0.0028], [0.0055, 0.0028], [0.0055, 0.0028], [0.0055, 0.0028], [0.0025, 0.0022]]
          width: [0, 1, 0]
      - name: costal_cartilage1
        mirror: true
        tube:
          path: [[-0.0455, 0.2263, 0.0895], [-0.0325, 0.2225, 0.108], [-0.021, 0.22, 0.111]]
          radius: [[0.0058, 0.0038], [0.0053, 0.0036], [0.0049, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage2
        mirror: true
        tube:
          path: [[-0.06, 0.1894, 0.1118], [-0.0378, 0.188, 0.124], [-0.0175, 0.188, 0.121]]
          radius: [[0.0058, 0.0038], [0.0053, 0.0036], [0.0049, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage3
        mirror: true
        tube:
          path: [[-0.0701, 0.1516, 0.123], [-0.0397, 0.1566, 0.131], [-0.0165, 0.162, 0.127]]
          radius: [[0.0058, 0.0038], [0.0053, 0.0036], [0.0049, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage4
        mirror: true
        tube:
          path: [[-0.0801, 0.1158, 0.1281], [-0.0442, 0.1272, 0.135], [-0.0165, 0.138, 0.131]]
          radius: [[0.0058, 0.0038], [0.0053, 0.0036], [0.0049, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage5
        mirror: true
        tube:
          path: [[-0.09, 0.08, 0.1281], [-0.0487, 0.0938, 0.1385], [-0.0165, 0.114, 0.1345]]
          radius: [[0.0058, 0.0038], [0.0053, 0.0036], [0.0049, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage6
        mirror: true
        tube:
          path: [[-0.0989, 0.0422, 0.1222], [-0.0525, 0.0646, 0.142], [-0.016, 0.092, 0.138]]
          radius: [[0.0058, 0.0038], [0.0053, 0.0036], [0.0049, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage7
        mirror: true
        tube:
          path: [[-0.1078, 0.0064, 0.1123], [-0.0549, 0.0379, 0.145], [-0.013, 0.073, 0.141]]
          radius: [[0.0058, 0.0038], [0.0053, 0.0036], [0.0049, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage8
        mirror: true
        tube:
          path: [[-0.1156, -0.0273, 0.0985], [-0.0844, 0.0056, 0.1246], [-0.0628, 0.0292, 0.1401]]
          radius: [[0.0052, 0.0038], [0.0048, 0.0036], [0.0044, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage9
        mirror: true
        tube:
          path: [[-0.1214, -0.0551, 0.0806], [-0.1005, -0.0247, 0.1058], [-0.0891, -0.0033, 0.1206]]
          radius: [[0.0052, 0.0038], [0.0048, 0.0036], [0.0044, 0.0035]]
          width: [0, 1, 0]
      - name: costal_cartilage10
        mirror: true
        tube:
          path: [[-0.1251, -0.0789, 0.0608], [-0.1098, -0.0516, 0.0865], [-0.1037, -0.0332, 0.102]]
          radius: [[0.0052, 0.0038], [0.0048, 0.0036], [0.0044, 0.0035]]
          width: [0, 1, 0]
      - name: manubrium
        tube:
          path: [[0, 0.232, 0.113], [0, 0.215, 0.116], [0, 0.198, 0.119], [0, 0.186, 0.121]]
          radius: [[0.024, 0.0065], [0.022, 0.0065], [0.0175, 0.006], [0.0145, 0.0058]]
          width: [1, 0, 0]
          power: 3
          cap: [0.004, 0.002]
      - name: jugular_notch
        op: subtract
        ellipsoid:
          centre: [0, 0.238, 0.115]
          radii: [0.008, 0.0065, 0.009]
      - name: sternum_body
        tube:
          path: [[0, 0.183, 0.122], [0, 0.15, 0.128], [0, 0.115, 0.133], [0, 0.085, 0.137], [0, 0.072, 0.139]]
          radius: [[0.0135, 0.0055], [0.015, 0.0055], [0.017, 0.0055], [0.015, 0.0052], [0.0105, 0.0048]]
          width: [1, 0, 0]
          power: 3
          cap: [0.002, 0.003]
      - name: xiphoid
        tube:
          path: [[0, 0.068, 0.139], [0, 0.055, 0.141], [0, 0.04, 0.141]]
          radius: [[0.0085, 0.0032], [0.0065, 0.003], [0.0035, 0.0025]]
          width: [1, 0, 0]
          cap: [0.002, null]
    landmarks:
      manubrium_top: [0, 0.23, 0.1203]
      sternum_mid: [0, 0.135, 0.1361]
      xiphoid: [-0.0003, 0.042, 0.1439]
      costal_5_r: [-0.0487, 0.0939, 0.1422]
      costal_6_r: [-0.0525, 0.0647, 0.1458]
      costal_7_r: [-0.0549, 0.038, 0.1488]
      rib5_lat_r: [-0.1222, 0.1179, 0.0653]
      rib8_lat_r: [-0.141, 0.0264, 0.0431]
      rib10_lat_r: [-0.1394, -0.0241, 0.0194]
      rib12_post_r: [-0.0725, -0.0086, -0.0343]

  # Hip bones (ilium wing with crest, acetabulum, pubis, ischium around the obturator
  # foramen) and the sacrum with the coccyx.
  pelvis:
    node: pelvis
    edge: 0.0062
    parts:
      - name: iliac_wing
        mirror: true
        tube:
          path: [[-0.1155, 0.0095, 0.0575], [-0.116, 0.0115, 0.043], [-0.112, 0.0185, 0.022], [-0.1065, 0.031, -0.002], [-0.0965, 0.0425, -0.028], [-0.0815, 0.047, -0.051], [-0.0655, 0.0455, -0.07], [-0.051, 0.036, -0.083]]
          radius: [[0.0065, 0.0055], [0.0381, 0.0045], [0.06, 0.004], [0.0673, 0.0036], [0.0653, 0.0038], [0.0537, 0.0045], [0.0352, 0.006], [0.0099, 0.008]]
          width: [[-0.3824, 0.8412, 0.3824], [-0.4194, 0.9044, 0.0786], [-0.4835, 0.8753, 0], [-0.5277, 0.8473, -0.0595], [-0.5129, 0.8497, -0.1225], [-0.4746, 0.8561, -0.2047], [-0.4117, 0.866, -0.2839], [-0.303, 0.8081, -0.5051]]
          bend: [0, 0.006, 0.01, 0.011, 0.01, 0.007, 0.004, 0]
          cap: [0.004, 0.006]
      - name: arcuate_line
        mirror: true
        tube:
          path: [[-0.046, 0.03, -0.062], [-0.058, 0.005, -0.038], [-0.066, -0.018, -0.012], [-0.07, -0.036, 0.012], [-0.066, -0.055, 0.03]]
          radius: [[0.0065, 0.006], [0.006, 0.0055], [0.0065, 0.006], [0.0075, 0.007], [0.008, 0.0075]]
      - name: iliac_crest
        mirror: true
        tube:
          path: [[-0.118, 0.015, 0.06], [-0.132, 0.046, 0.046], [-0.141, 0.071, 0.022], [-0.142, 0.088, -0.006], [-0.13, 0.098, -0.036], [-0.107, 0.093, -0.062], [-0.08, 0.076, -0.08], [-0.054, 0.044, -0.088]]
          radius: [[0.0055, 0.0065], [0.006, 0.006], [0.0075, 0.0065], [0.0065, 0.0065], [0.006, 0.0065], [0.006, 0.0065], [0.0065, 0.007], [0.0075, 0.0075]]
          width: [0, 1, 0]
      - name: asis
        mirror: true
        ellipsoid:
          centre: [-0.118, 0.013, 0.062]
          radii: [0.0065, 0.0075, 0.0065]
      - name: aiis
        mirror: true
        ellipsoid:
          centre: [-0.104, -0.028, 0.045]
          radii: [0.006, 0.007, 0.0055]
      - name: ilium_body
        mirror: true
        tube:
          path: [[-0.087, -0.05, -0.004], [-0.093, -0.028, -0.01], [-0.098, -0.005, -0.014]]
          radius: [[0.022, 0.012], [0.02, 0.009], [0.017, 0.005]]
          width: [0.2, 0, -1]
      - name: ilium_posterior
        mirror: true
        tube:
          path: [[-0.083, -0.05, -0.026], [-0.072, -0.014, -0.055], [-0.058, 0.018, -0.077], [-0.05, 0.038, -0.087]]
          radius: [[0.011, 0.01], [0.011, 0.009], [0.012, 0.01], [0.009, 0.009]]
          width: [1, 0, 0]
      - name: acetabulum
        mirror: true
        ellipsoid:
          centre: [-0.0796, -0.055, -0.0031]
          radii: [0.033, 0.033, 0.033]
      - name: acetabular_fossa
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.085, -0.06, 0]
          radii: [0.026, 0.026, 0.026]
      - name: acetabular_opening
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.1054, -0.0786, 0.0117]
          radii: [0.036, 0.036, 0.036]
      - name: obturator_ring
        mirror: true
        tube:
          path: [[-0.072, -0.073, 0.026], [-0.046, -0.077, 0.049], [-0.021, -0.085, 0.06], [-0.018, -0.107, 0.055], [-0.031, -0.126, 0.037], [-0.047, -0.138, 0.01], [-0.06, -0.139, -0.021], [-0.073, -0.114, -0.024], [-0.081, -0.087, -0.008]]
          radius: [[0.011, 0.01], [0.009, 0.008], [0.0095, 0.0085], [0.008, 0.0062], [0.0068, 0.0052], [0.0075, 0.006], [0.012, 0.0105], [0.0115, 0.0105], [0.0125, 0.0115]]
          closed: true
      - name: pubic_body
        mirror: true
        ellipsoid:
          centre: [-0.0122, -0.096, 0.06]
          radii: [0.0105, 0.019, 0.0085]
          rotate: [-20, 0, 0]
      - name: pubic_tubercle
        mirror: true
        ellipsoid:
          centre: [-0.024, -0.078, 0.066]
          radii: [0.0045, 0.004, 0.0045]
      - name: ischial_tuberosity
        mirror: true
        ellipsoid:
          centre: [-0.06, -0.138, -0.03]
          radii: [0.0105, 0.016, 0.0125]
          rotate: [-25, 0, 0]
      - name: ischial_spine
        mirror: true
        tube:
          path: [[-0.074, -0.088, -0.03], [-0.064, -0.091, -0.048], [-0.057, -0.093, -0.056]]
          radius: [[0.006, 0.006], [0.004, 0.0035], [0.0025, 0.0025]]
      - name: sacrum
        tube:
          path: [[0, 0.03, -0.052], [0, 0.008, -0.067], [0, -0.014, -0.08], [0, -0.034, -0.089], [0, -0.051, -0.093]]
          radius: [[0.047, 0.013], [0.041, 0.011], [0.03, 0.009], [0.019, 0.007], [0.011, 0.005]]
          width: [1, 0, 0]
          bend: [0.01, 0.009, 0.006, 0.003, 0]
          cap: [0.008, null]
      - name: s1_body
        ellipsoid:
          centre: [0, 0.031, -0.045]
          radii: [0.024, 0.0105, 0.0165]
          rotate: [35, 0, 0]
          power: [2.2, 4]
      - name: sacral_ala
        mirror: true
        ellipsoid:
          centre: [-0.03, 0.03, -0.055]
          radii: [0.021, 0.012, 0.016]
          rotate: [30, 0, 0]
      - name: median_sacral_crest
        tube:
          path: [[0, 0.022, -0.066], [0, -0.002, -0.081], [0, -0.025, -0.092], [0, -0.04, -0.097]]
          radius: [[0.0025, 0.004], [0.0025, 0.004], [0.002, 0.0035], [0.0015, 0.003]]
          width: [1, 0, 0]
      - name: sacral_foramen1
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.014, 0.015, -0.051]
          radii: [0.0035, 0.0035, 0.008]
          rotate: [40, 0, 0]
      - name: sacral_foramen2
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.0125, -0.007, -0.066]
          radii: [0.0032, 0.0035, 0.008]
          rotate: [40, 0, 0]
      - name: sacral_foramen3
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.011, -0.027, -0.076]
          radii: [0.0029, 0.0035, 0.008]
          rotate: [40, 0, 0]
      - name: sacral_foramen4
        op: subtract
        mirror: true
        ellipsoid:
          centre: [-0.0095, -0.043, -0.083]
          radii: [0.0026, 0.0035, 0.008]
          rotate: [40, 0, 0]
      - name: coccyx
        tube:
          path: [[0, -0.055, -0.094], [0, -0.068, -0.093], [0, -0.08, -0.089], [0, -0.09, -0.083]]
          radius: [[0.0085, 0.0045], [0.0065, 0.004], [0.0048, 0.0035], [0.0032, 0.003]]
          width: [1, 0, 0]
          cap: [0, null]
    landmarks:
      iliac_crest_ant_r: [-0.1304, 0.0534, 0.0471]
      iliac_crest_mid_r: [-0.1423, 0.0951, -0.0058]
      iliac_crest_post_r: [-0.0797, 0.0837, -0.0806]
      asis_r: [-0.1181, 0.015, 0.0681]
      aiis_r: [-0.1039, -0.0281, 0.0508]
      pubic_tubercle_r: [-0.0239, -0.0781, 0.0708]
      pubic_symphysis: [0, -0.095, 0.0665]
      ischial_tuberosity_r: [-0.0622, -0.1514, -0.0333]
      sacrum_post: [-0.0004, -0.0017, -0.0855]
      coccyx: [0.0003, -0.0926, -0.0845]
      gluteal_surface_r: [-0.1054, 0.0444, -0.0252]

  # S-shaped clavicle from the sternoclavicular joint (node pivot) to the acromion.
  clavicle_r:
    node: clavicle_r
    edge: 0.0036
    parts:
      - name: clavicle
        tube:
          path: [[-0.008, 0.005, 0.001], [-0.024, 0.009, 0.008], [-0.049, 0.015, 0.009], [-0.078, 0.022, -0.002], [-0.103, 0.028, -0.023], [-0.126, 0.033, -0.045], [-0.1492, 0.0338, -0.0685]]
          radius: [[0.0105, 0.0095], [0.0085, 0.0078], [0.0066, 0.0062], [0.0062, 0.0056], [0.0075, 0.005], [0.0092, 0.0046], [0.0105, 0.0048]]
          width: [0, 0, 1]
    landmarks:
      medial: [-0.0229, 0.0091, 0.0166]
      mid: [-0.073, 0.0267, 0.0019]
      lateral: [-0.128, 0.0378, -0.043]

  # Scapula: thin triangular blade hugging the back of the rib cage, spine and acromion,
  # coracoid process, glenoid cavity facing the humeral head.
  scapula_r:
    node: clavicle_r
    edge: 0.0045
    parts:
      - name: blade
        tube:
          path: [[-0.086, 0.01, -0.1265], [-0.088, -0.01, -0.1285], [-0.0895, -0.035, -0.132], [-0.0835, -0.06, -0.1405], [-0.077, -0.085, -0.1485], [-0.071, -0.11, -0.155], [-0.067, -0.1325, -0.1603]]
          radius: [[0.0421, 0.0032], [0.0485, 0.0032], [0.0499, 0.0032], [0.0403, 0.0032], [0.0287, 0.0032], [0.0163, 0.0032], [0.004, 0.0032]]
          width: [[-0.6644, 0, 0.7474], [-0.6808, 0, 0.7324], [-0.7121, 0, 0.7021], [-0.7315, 0, 0.6819], [-0.7328, 0, 0.6805], [-0.7372, 0, 0.6757], [-0.4815, -0.2408, 0.8427]]
          bend: [-0.009, -0.009, -0.009, -0.009, -0.0086, -0.0049, -0.0006]
          cap: [0.003, 0.004]
      - name: lateral_border
        tube:
          path: [[-0.121, -0.01, -0.093], [-0.125, -0.035, -0.097], [-0.113, -0.06, -0.113], [-0.098, -0.085, -0.129], [-0.083, -0.11, -0.144], [-0.068, -0.133, -0.1585]]
          radius: [[0.005, 0.005], [0.0055, 0.005], [0.005, 0.0045], [0.0045, 0.004], [0.004, 0.0035], [0.0045, 0.004]]
      - name: medial_border
        tube:
          path: [[-0.058, 0.01, -0.158], [-0.055, -0.01, -0.164], [-0.054, -0.035, -0.167], [-0.054, -0.06, -0.168], [-0.056, -0.085, -0.168], [-0.059, -0.11, -0.166], [-0.066, -0.132, -0.162]]
          radius: [[0.0028, 0.0028], [0.0028, 0.0028], [0.0028, 0.0028], [0.0028, 0.0028], [0.0028, 0.0028], [0.0028, 0.0028], [0.0028, 0.0028]]
      - name: superior_border
        tube:
          path: [[-0.058, 0.01, -0.158], [-0.083, 0.014, -0.135], [-0.108, 0.011, -0.105]]
          radius: [[0.003, 0.003], [0.003, 0.003], [0.003, 0.003]]
      - name: glenoid
        ellipsoid:
          centre: [-0.1337, -0.0166, -0.067]
          radii: [0.0075, 0.019, 0.0135]
          rotate: [0, 22, 0]
      - name: glenoid_fit
        op: subtract
        ellipsoid:
          centre: [-0.163, -0.015, -0.055]
          radii: [0.0255, 0.0255, 0.0255]
      - name: neck
        tube:
          path: [[-0.1302, -0.0168, -0.0685], [-0.118, -0.017, -0.087], [-0.11, -0.02, -0.102]]
          radius: [[0.011, 0.0075], [0.012, 0.006], [0.014, 0.004]]
          width: [0, 1, 0]
      - name: supraglenoid_tubercle
        ellipsoid:
          centre: [-0.1374, 0.0027, -0.0677]
          radii: [0.004, 0.004, 0.004]
      - name: infraglenoid_tubercle
        ellipsoid:
          centre: [-0.1334, -0.0383, -0.0687]
          radii: [0.0045, 0.005, 0.0045]
      - name: spine
        tube:
          path: [[-0.0568, -0.031, -0.174], [-0.0771, -0.023, -0.1784], [-0.1008, -0.011, -0.1722], [-0.1224, 0.002, -0.1564], [-0.1386, 0.015, -0.1346], [-0.146, 0.024, -0.107], [-0.16, 0.028, -0.087], [-0.17, 0.027, -0.069], [-0.175, 0.025, -0.057]]
          radius: [[0.005, 0.003], [0.0085, 0.003], [0.0115, 0.0032], [0.0125, 0.0035], [0.0115, 0.004], [0.0095, 0.0045], [0.0115, 0.0042], [0.0115, 0.0042], [0.009, 0.0042]]
          width: [[0.0526, 0, -0.9986], [-0.1767, 0, -0.9843], [-0.508, 0, -0.8614], [-0.7071, 0, -0.7071], [-0.8046, 0, -0.5939], [-0.8229, 0, -0.5682], [-0.8455, 0, -0.534], [-0.8944, 0, -0.4472], [-0.9231, 0, -0.3846]]
          bend: [0, 0, 0, 0, 0, 0, -0.002, -0.002, -0.001]
      - name: spine_crest
        tube:
          path: [[-0.0786, -0.023, -0.1868], [-0.1067, -0.011, -0.1821], [-0.1313, 0.002, -0.1653], [-0.1479, 0.015, -0.1415]]
          radius: [[0.0042, 0.0042], [0.0048, 0.0048], [0.0052, 0.0052], [0.0052, 0.0052]]
      - name: coracoid
        tube:
          path: [[-0.114, 0.005, -0.092], [-0.12, 0.017, -0.077], [-0.126, 0.02, -0.057], [-0.133, 0.013, -0.035], [-0.137, 0.007, -0.024]]
          radius: [[0.0065, 0.006], [0.0062, 0.0055], [0.0058, 0.005], [0.0052, 0.0045], [0.0045, 0.004]]
    landmarks:
      acromion: [-0.1787, 0.0271, -0.0545]
      spine_mid: [-0.107, -0.0104, -0.187]
      spine_root: [-0.057, -0.034, -0.1734]
      coracoid: [-0.1388, 0.0061, -0.0205]
      supraglenoid: [-0.1385, 0.0065, -0.0676]
      infraglenoid: [-0.1321, -0.0428, -0.0698]
      inferior_angle: [-0.0667, -0.1366, -0.161]
      medial_border_mid: [-0.0528, -0.065, -0.1706]
      supraspinous_fossa: [-0.0817, -0.0001, -0.1377]
      infraspinous_fossa: [-0.0761, -0.0652, -0.1515]

  # Humerus: head centred on the shoulder pivot, greater/lesser tubercles, shaft with the
  # deltoid tuberosity, flattened distal end with epicondyles, trochlea and capitulum at the elbow pivot.
  humerus_r:
    node: shoulder_r
    edge: 0.0034
    parts:
      - name: head
        ellipsoid:
          centre: [0, 0, 0]
          radii: [0.0235, 0.0235, 0.0235]
      - name: anatomical_neck
        ellipsoid:
          centre: [-0.011, -0.01, 0.001]
          radii: [0.019, 0.02, 0.019]
      - name: greater_tubercle
        ellipsoid:
          centre: [-0.0205, 0.002, 0.002]
          radii: [0.0105, 0.016, 0.0135]
          rotate: [0, 0, -8]
      - name: lesser_tubercle
        ellipsoid:
          centre: [-0.006, -0.01, 0.0175]
          radii: [0.0065, 0.009, 0.0055]
      - name: bicipital_groove
        op: subtract
        tube:
          path: [[-0.0135, 0.004, 0.0235], [-0.0135, -0.025, 0.0195], [-0.0135, -0.055, 0.0145]]
          radius: [[0.003, 0.003], [0.0028, 0.0028], [0.0022, 0.0022]]
      - name: shaft
        tube:
          path: [[-0.01, -0.02, 0], [-0.011, -0.065, 0.001], [-0.012, -0.15, 0.001], [-0.013, -0.22, -0.001], [-0.0145, -0.258, -0.003], [-0.0155, -0.285, -0.0045], [-0.0165, -0.306, -0.005]]
          radius: [[0.019, 0.018], [0.0135, 0.0125], [0.0115, 0.0108], [0.0115, 0.01], [0.015, 0.0092], [0.025, 0.0088], [0.03, 0.0085]]
          width: [1, 0, 0]
          cap: [null, 0.007]
      - name: deltoid_tuberosity
        tube:
          path: [[-0.0205, -0.095, 0.004], [-0.0225, -0.125, 0.004], [-0.0215, -0.155, 0.003]]
          radius: [[0.003, 0.003], [0.0038, 0.0038], [0.0025, 0.0025]]
      - name: lateral_supracondylar_ridge
        tube:
          path: [[-0.0225, -0.215, -0.002], [-0.031, -0.262, -0.003], [-0.041, -0.292, -0.004]]
          radius: [[0.0025, 0.0025], [0.003, 0.0035], [0.004, 0.0045]]
      - name: medial_supracondylar_ridge
        tube:
          path: [[-0.004, -0.232, -0.002], [0.003, -0.268, -0.003], [0.0105, -0.298, -0.005]]
          radius: [[0.0025, 0.0025], [0.003, 0.0035], [0.0045, 0.0045]]
      - name: trochlea_capitulum
        tube:
          path: [[-0.044, -0.32, 0.0045], [-0.037, -0.32, 0.006], [-0.028, -0.32, 0.0045], [-0.023, -0.32, 0.0015], [-0.0145, -0.32, 0], [-0.0065, -0.32, -0.0005], [-0.001, -0.32, -0.001]]
          radius: [[0.0072, 0.0072], [0.0105, 0.0105], [0.0084, 0.0084], [0.0103, 0.0103], [0.009, 0.009], [0.0118, 0.0118], [0.0122, 0.0122]]
          width: [0, 1, 0]
          cap: [0.0045, 0.003]
      - name: medial_epicondyle
        ellipsoid:
          centre: [0.0095, -0.3085, -0.0065]
          radii: [0.0095, 0.0075, 0.007]
      - name: lateral_epicondyle
        ellipsoid:
          centre: [-0.042, -0.305, -0.0045]
          radii: [0.006, 0.0085, 0.0065]
      - name: olecranon_fossa
        op: subtract
        ellipsoid:
          centre: [-0.015, -0.296, -0.0175]
          radii: [0.0085, 0.011, 0.0065]
      - name: coronoid_fossa
        op: subtract
        ellipsoid:
          centre: [-0.012, -0.302, 0.0105]
          radii: [0.0065, 0.0065, 0.004]
    landmarks:
      greater_tubercle: [-0.0305, 0.006, 0.004]
      lesser_tubercle: [-0.0061, -0.01, 0.0232]
      bicipital_groove_top: [-0.0129, -0.0038, 0.0195]
      bicipital_groove_bottom: [-0.0141, -0.07, 0.0133]
      deltoid_tuberosity: [-0.0264, -0.125, 0.0044]
      shaft_ant_mid: [-0.012, -0.16, 0.0118]
      shaft_ant_distal: [-0.0136, -0.2448, 0.0075]
      shaft_post_prox: [-0.0111, -0.08, -0.0112]
      shaft_post_mid: [-0.012, -0.16, -0.0101]
      shaft_post_distal: [-0.0134, -0.2449, -0.012]
      lateral_supracondylar_ridge: [-0.0328, -0.27, -0.0001]
      lateral_epicondyle: [-0.0481, -0.3059, -0.0041]
      medial_epicondyle: [0.0189, -0.309, -0.006]
      trochlea_ant: [-0.0145, -0.32, 0.0095]
      olecranon_fossa: [-0.015, -0.2941, -0.0116]

  # Ulna: olecranon and coronoid process gripping the trochlea (the elbow pivot), tapering
  # shaft, head and styloid at the wrist.
  ulna_r:
    node: elbow_r
    edge: 0.0034
    parts:
      - name: proximal
        ellipsoid:
          centre: [0.0015, -0.008, -0.008]
          radii: [0.0095, 0.0175, 0.017]
      - name: olecranon
        ellipsoid:
          centre: [0.0005, 0.01, -0.024]
          radii: [0.0085, 0.0105, 0.0072]
      - name: coronoid
        ellipsoid:
          centre: [0.0015, -0.0135, 0.0105]
          radii: [0.0075, 0.0055, 0.0075]
      - name: trochlear_notch
        op: subtract
        tube:
          path: [[-0.016, 0, 0], [-0.0145, 0, 0], [0, 0, 0], [0.014, 0, -0.001], [0.016, 0, -0.001]]
          radius: [[0.012, 0.012], [0.012, 0.012], [0.0107, 0.0107], [0.0138, 0.0138], [0.0138, 0.0138]]
          width: [0, 1, 0]
          cap: [0, 0]
      - name: radial_notch
        op: subtract
        tube:
          path: [[-0.022, 0.003, 0.01], [-0.022, -0.015, 0.01], [-0.022, -0.025, 0.01]]
          radius: [[0.0125, 0.0125], [0.0125, 0.0125], [0.0125, 0.0125]]
          cap: [0, 0]
      - name: shaft
        tube:
          path: [[0.0025, -0.016, -0.009], [0.003, -0.05, -0.0095], [0.0028, -0.12, -0.0075], [0.0018, -0.19, -0.0045], [0.0005, -0.232, -0.0015], [0, -0.2445, -0.001]]
          radius: [[0.0105, 0.0105], [0.0085, 0.008], [0.0068, 0.0062], [0.0058, 0.0055], [0.0058, 0.0058], [0.0072, 0.0072]]
      - name: interosseous_crest
        tube:
          path: [[-0.004, -0.045, -0.004], [-0.0045, -0.12, -0.0025], [-0.004, -0.19, -0.0005]]
          radius: [[0.0025, 0.0025], [0.0028, 0.0028], [0.002, 0.002]]
      - name: head
        ellipsoid:
          centre: [0, -0.246, -0.001]
          radii: [0.0082, 0.0078, 0.0082]
      - name: styloid
        tube:
          path: [[0.003, -0.25, -0.006], [0.0045, -0.2575, -0.0075], [0.005, -0.2625, -0.008]]
          radius: [[0.0032, 0.0032], [0.0025, 0.0025], [0.0017, 0.0017]]
    landmarks:
      olecranon: [0.0005, 0.0202, -0.0264]
      coronoid: [0.0015, -0.0171, 0.0162]
      tuberosity: [0.0028, -0.0296, 0.0004]
      shaft_post_mid: [0.0028, -0.12, -0.014]
      head: [0.0079, -0.2461, -0.0041]
      styloid: [0.005, -0.2644, -0.008]

  # Radius: disc-shaped head under the capitulum (the pronation pivot), neck, bicipital
  # tuberosity, laterally bowed shaft widening to the distal end with the styloid (thumb side, +z).
  radius_r:
    node: radioulnar_r
    edge: 0.0034
    parts:
      - name: head
        tube:
          path: [[0, -0.0015, 0], [0, -0.007, 0], [0, -0.0125, 0]]
          radius: [[0.0105, 0.0105], [0.0106, 0.0106], [0.01, 0.01]]
          width: [1, 0, 0]
          power: 2
          cap: [0.0012, 0.002]
      - name: fovea
        op: subtract
        ellipsoid:
          centre: [0.001, 0.0095, -0.004]
          radii: [0.013, 0.013, 0.013]
      - name: shaft
        tube:
          path: [[0, -0.01, 0], [0.0005, -0.024, 0], [-0.002, -0.07, 0.001], [-0.002, -0.14, 0.004], [0.004, -0.195, 0.0075], [0.0105, -0.226, 0.0095], [0.012, -0.237, 0.01]]
          radius: [[0.008, 0.008], [0.0064, 0.0064], [0.0074, 0.007], [0.0083, 0.0074], [0.0115, 0.0084], [0.0155, 0.0093], [0.016, 0.0093]]
          width: [0, 0, 1]
          cap: [null, 0.0035]
      - name: tuberosity
        ellipsoid:
          centre: [0.0045, -0.036, 0.0015]
          radii: [0.005, 0.0095, 0.005]
      - name: styloid
        tube:
          path: [[0.0105, -0.232, 0.017], [0.0102, -0.242, 0.0215], [0.0098, -0.2495, 0.0235]]
          radius: [[0.0055, 0.0055], [0.0045, 0.0045], [0.003, 0.003]]
      - name: dorsal_tubercle
        ellipsoid:
          centre: [0.0018, -0.221, 0.0085]
          radii: [0.0028, 0.0065, 0.0028]
      - name: ulnar_notch
        op: subtract
        ellipsoid:
          centre: [0.022, -0.236, -0.011]
          radii: [0.0098, 0.0098, 0.0098]
    landmarks:
      head: [-0.0108, -0.008, -0.0001]
      tuberosity: [0.0097, -0.036, 0.0014]
      shaft_lat_mid: [-0.0102, -0.12, 0.0029]
      styloid: [0.0098, -0.2525, 0.0245]
      distal_dorsal: [-0.0015, -0.2142, 0.0084]

  # Hand in the neutral (mid-prone) pose: palm toward the thigh (+x), thumb forward (+z),
  # fingers down and gently curled. Carpals, 5 metacarpals and the phalanges are separate pieces.
  hand_r:
    node: wrist_r
    edge: 0.0038
    parts:
      - name: scaphoid
        ellipsoid:
          centre: [0.0005, -0.0055, 0.0125]
          radii: [0.0072, 0.006, 0.0078]
          rotate: [0, 0, 20]
          power: [2.3, 2.3]
      - name: lunate
        ellipsoid:
          centre: [0, -0.0045, 0.0005]
          radii: [0.0078, 0.0062, 0.0055]
          power: [2.3, 2.3]
      - name: triquetrum
        ellipsoid:
          centre: [-0.0005, -0.0085, -0.0105]
          radii: [0.0068, 0.0058, 0.005]
          power: [2.3, 2.3]
      - name: pisiform
        ellipsoid:
          centre: [0.0088, -0.0095, -0.0125]
          radii: [0.0038, 0.004, 0.0038]
          power: [2.3, 2.3]
      - name: trapezium
        ellipsoid:
          centre: [0.0035, -0.0215, 0.0205]
          radii: [0.006, 0.0065, 0.006]
          power: [2.3, 2.3]
      - name: trapezoid
        ellipsoid:
          centre: [0, -0.0235, 0.0098]
          radii: [0.006, 0.0062, 0.0045]
          power: [2.3, 2.3]
      - name: capitate
        ellipsoid:
          centre: [-0.0005, -0.0225, -0.0005]
          radii: [0.0078, 0.0095, 0.0055]
          power: [2.3, 2.3]
      - name: hamate
        ellipsoid:
          centre: [0, -0.021, -0.012]
          radii: [0.0072, 0.0085, 0.0058]
          power: [2.3, 2.3]
      - name: hamate_hook
        ellipsoid:
          centre: [0.0088, -0.0235, -0.013]
          radii: [0.004, 0.004, 0.003]
          power: [2.3, 2.3]
      - name: index
        digit:
          base: [0.0005, -0.0345, 0.0115]
          direction: [0.05, -1, 0.13]
          palmar: [1, 0, 0]
          lengths: [0.064, 0.039, 0.023, 0.0165]
          flexion: [0, 18, 28, 12]
          radius: [[0.0065, 0.0043, 0.006], [0.0056, 0.004, 0.0047], [0.0046, 0.0034, 0.0038], [0.0039, 0.0025, 0.003]]
          flatness: 0.82
          nodes: [null, index_proximal_r, index_middle_r, index_distal_r]
      - name: middle
        digit:
          base: [-0.0005, -0.0355, -0.0005]
          direction: [0.05, -1, 0.03]
          palmar: [1, 0, 0]
          lengths: [0.062, 0.044, 0.027, 0.018]
          flexion: [0, 22, 34, 14]
          radius: [[0.0065, 0.0043, 0.006], [0.0056, 0.004, 0.0047], [0.0046, 0.0034, 0.0038], [0.0039, 0.0025, 0.003]]
          flatness: 0.82
          nodes: [null, middle_proximal_r, middle_middle_r, middle_distal_r]
      - name: ring
        digit:
          base: [0, -0.0335, -0.0118]
          direction: [0.07, -1, -0.07]
          palmar: [1, 0, 0]
          lengths: [0.055, 0.041, 0.026, 0.0175]
          flexion: [0, 27, 40, 16]
          radius: [[0.0062, 0.004, 0.0057], [0.0053, 0.0038, 0.0045], [0.0044, 0.0032, 0.0036], [0.0037, 0.0023, 0.0029]]
          flatness: 0.82
          nodes: [null, ring_proximal_r, ring_middle_r, ring_distal_r]
      - name: little
        digit:
          base: [0.0015, -0.0305, -0.0215]
          direction: [0.11, -1, -0.15]
          palmar: [1, 0, 0]
          lengths: [0.05, 0.032, 0.019, 0.0155]
          flexion: [0, 32, 44, 16]
          radius: [[0.0055, 0.0036, 0.0051], [0.0048, 0.0034, 0.004], [0.0039, 0.0029, 0.0032], [0.0033, 0.0021, 0.0026]]
          flatness: 0.82
          nodes: [null, little_proximal_r, little_middle_r, little_distal_r]
      - name: thumb
        digit:
          base: [0.0065, -0.0275, 0.0245]
          direction: [0.36, -0.84, 0.36]
          palmar: [0.55, -0.05, -0.83]
          lengths: [0.045, 0.031, 0.023]
          flexion: [0, 12, 18]
          radius: [[0.0066, 0.0042, 0.0058], [0.0056, 0.0038, 0.0045], [0.0044, 0.0028, 0.0032]]
          flatness: 0.82
          nodes: [null, thumb_proximal_r, thumb_distal_r]
    landmarks:
      palm_base: [0.0056, -0.0295, -0.0004]
      dorsum_base: [-0.0049, -0.0389, 0.0001]
      metacarpal2_base: [-0.0041, -0.0385, 0.0115]
      metacarpal3_base: [-0.0051, -0.0395, -0.0005]
      knuckle3: [-0.0005, -0.0959, 0.0013]

  # Femur: head centred on the hip pivot, neck (125 deg neck-shaft angle, anteverted), greater
  # and lesser trochanters, anteriorly bowed shaft with the linea aspera, condyles at the knee.
  femur_r:
    node: hip_r
    edge: 0.0047
    parts:
      - name: head
        ellipsoid:
          centre: [0, 0, 0]
          radii: [0.0235, 0.0235, 0.0235]
      - name: neck
        tube:
          path: [[-0.008, -0.005, -0.002], [-0.026, -0.016, -0.008], [-0.046, -0.031, -0.013]]
          radius: [[0.0165, 0.0145], [0.0152, 0.0122], [0.0195, 0.016]]
          width: [0, 1, 0]
      - name: greater_trochanter
        ellipsoid:
          centre: [-0.0595, -0.0135, -0.0105]
          radii: [0.0135, 0.022, 0.0175]
          rotate: [0, 0, 8]
      - name: lesser_trochanter
        ellipsoid:
          centre: [-0.0305, -0.0625, -0.0165]
          radii: [0.0075, 0.01, 0.0072]
          rotate: [0, 0, -30]
      - name: intertrochanteric_crest
        tube:
          path: [[-0.059, -0.02, -0.0225], [-0.046, -0.045, -0.0215], [-0.034, -0.062, -0.0175]]
          radius: [[0.005, 0.005], [0.0045, 0.0045], [0.004, 0.004]]
      - name: intertrochanteric_line
        tube:
          path: [[-0.062, -0.016, 0.0055], [-0.049, -0.044, 0.0085], [-0.039, -0.064, 0.004]]
          radius: [[0.0035, 0.0035], [0.003, 0.003], [0.003, 0.003]]
      - name: shaft
        tube:
          path: [[-0.05, -0.035, -0.008], [-0.045, -0.075, -0.006], [-0.038, -0.15, -0.001], [-0.029, -0.23, 0.002], [-0.019, -0.31, 0.001], [-0.012, -0.355, -0.001], [-0.009, -0.385, -0.0025], [-0.0078, -0.405, -0.003], [-0.0072, -0.422, -0.0035]]
          radius: [[0.022, 0.019], [0.0155, 0.0145], [0.0137, 0.013], [0.0131, 0.013], [0.0137, 0.0135], [0.018, 0.015], [0.03, 0.0215], [0.0395, 0.0285], [0.0405, 0.0295]]
          width: [1, 0, 0]
          power: 2.3
          cap: [null, 0.0235]
      - name: linea_aspera
        tube:
          path: [[-0.0445, -0.08, -0.0175], [-0.0375, -0.15, -0.0125], [-0.029, -0.23, -0.0105], [-0.0205, -0.305, -0.0115], [-0.014, -0.345, -0.015]]
          radius: [[0.003, 0.0045], [0.003, 0.0045], [0.003, 0.0045], [0.003, 0.004], [0.0025, 0.003]]
          width: [1, 0, 0]
      - name: gluteal_tuberosity
        tube:
          path: [[-0.0445, -0.082, -0.0175], [-0.053, -0.055, -0.0155], [-0.056, -0.04, -0.014]]
          radius: [[0.003, 0.004], [0.0035, 0.0045], [0.003, 0.004]]
          width: [0, 0, 1]
      - name: medial_condyle
        ellipsoid:
          centre: [0.0135, -0.4235, -0.0105]
          radii: [0.013, 0.0225, 0.022]
          rotate: [0, -6, 0]
      - name: lateral_condyle
        ellipsoid:
          centre: [-0.0285, -0.421, -0.009]
          radii: [0.0135, 0.0215, 0.0215]
          rotate: [0, 6, 0]
      - name: patellar_groove
        op: subtract
        ellipsoid:
          centre: [-0.0095, -0.406, 0.0355]
          radii: [0.006, 0.027, 0.0085]
      - name: intercondylar_notch
        op: subtract
        ellipsoid:
          centre: [-0.0075, -0.448, -0.0205]
          radii: [0.0085, 0.0195, 0.024]
      - name: medial_epicondyle
        ellipsoid:
          centre: [0.0265, -0.413, -0.004]
          radii: [0.007, 0.01, 0.01]
      - name: lateral_epicondyle
        ellipsoid:
          centre: [-0.0415, -0.41, -0.002]
          radii: [0.006, 0.009, 0.009]
      - name: adductor_tubercle
        ellipsoid:
          centre: [0.0215, -0.394, -0.0085]
          radii: [0.005, 0.006, 0.005]
    landmarks:
      head: [0.0147, 0.0174, 0.0067]
      greater_trochanter: [-0.0731, -0.008, -0.008]
      lesser_trochanter: [-0.0273, -0.0658, -0.022]
      gluteal_tuberosity: [-0.0536, -0.0604, -0.022]
      linea_aspera_prox: [-0.0424, -0.0999, -0.0207]
      linea_aspera_mid: [-0.0321, -0.2, -0.0156]
      linea_aspera_distal: [-0.0208, -0.305, -0.0157]
      shaft_ant_prox: [-0.0445, -0.1, 0.0096]
      shaft_ant_mid: [-0.032, -0.21, 0.0148]
      shaft_lat_mid: [-0.0449, -0.21, 0.0015]
      shaft_med_mid: [-0.0178, -0.2099, 0.0014]
      intertrochanteric_ant: [-0.05, -0.044, 0.0114]
      medial_condyle_post: [0.0136, -0.4235, -0.0324]
      lateral_condyle_post: [-0.0286, -0.4205, -0.0303]
      medial_epicondyle: [0.0336, -0.413, -0.0044]
      lateral_epicondyle: [-0.0476, -0.4099, -0.0018]
      patellar_groove: [-0.0094, -0.4006, 0.0246]
      adductor_tubercle: [0.0274, -0.3934, -0.0087]

  # Patella: rounded triangular sesamoid in front of the femoral groove, apex down.
  patella_r:
    node: knee_r
    edge: 0.0042
    parts:
      - name: body
        ellipsoid:
          centre: [-0.0015, 0.0135, 0.0375]
          radii: [0.0215, 0.0205, 0.0098]
          rotate: [-8, 0, 0]
      - name: apex
        ellipsoid:
          centre: [-0.0015, -0.0025, 0.039]
          radii: [0.0115, 0.01, 0.008]
          rotate: [-8, 0, 0]
    landmarks:
      superior: [-0.0015, 0.0333, 0.0382]
      inferior: [-0.0015, -0.0126, 0.0395]
      centre: [-0.0015, 0.0135, 0.0476]

  # Tibia: broad plateau (two condyles) below the femoral condyles, tuberosity, shaft with an
  # anterior crest, distal end with the medial malleolus beside the talus.
  tibia_r:
    node: knee_r
    edge: 0.0046
    parts:
      - name: shaft
        tube:
          path: [[0, -0.0355, -0.0075], [0, -0.045, -0.0075], [0, -0.06, -0.007], [0.0005, -0.08, -0.0065], [0.001, -0.105, -0.006], [0.0015, -0.2, -0.007], [0.0025, -0.3, -0.01], [0.003, -0.36, -0.013], [0.003, -0.382, -0.0145], [0.003, -0.392, -0.015]]
          radius: [[0.039, 0.0265], [0.0395, 0.027], [0.0365, 0.0245], [0.027, 0.0205], [0.0175, 0.0155], [0.0132, 0.0123], [0.012, 0.0112], [0.015, 0.0135], [0.0195, 0.0165], [0.0205, 0.0175]]
          width: [1, 0, 0]
          power: 2.3
          cap: [0.0035, 0.004]
      - name: tuberosity
        ellipsoid:
          centre: [0.0015, -0.075, 0.012]
          radii: [0.0095, 0.0185, 0.0058]
      - name: medial_condyle
        ellipsoid:
          centre: [0.024, -0.045, -0.0085]
          radii: [0.015, 0.011, 0.0235]
      - name: lateral_condyle
        ellipsoid:
          centre: [-0.0245, -0.045, -0.0105]
          radii: [0.014, 0.0105, 0.0215]
      - name: intercondylar_eminence
        ellipsoid:
          centre: [0.0005, -0.034, -0.008]
          radii: [0.007, 0.004, 0.01]
      - name: anterior_crest
        tube:
          path: [[0.0015, -0.082, 0.0085], [0.001, -0.15, 0.0045], [0.0015, -0.25, 0.0015], [0.0025, -0.335, -0.0025]]
          radius: [[0.003, 0.003], [0.003, 0.003], [0.0028, 0.0028], [0.002, 0.002]]
      - name: medial_malleolus
        tube:
          path: [[0.0185, -0.383, -0.0145], [0.022, -0.403, -0.015], [0.0235, -0.414, -0.015]]
          radius: [[0.009, 0.007], [0.008, 0.0062], [0.0062, 0.005]]
          width: [0, 0, 1]
    landmarks:
      tuberosity: [0.0015, -0.0721, 0.018]
      medial_condyle: [0.039, -0.0507, -0.0088]
      lateral_condyle: [-0.039, -0.0507, -0.0088]
      pes_anserinus: [0.0178, -0.0951, 0.0048]
      shaft_ant_lat_prox: [-0.0125, -0.1054, 0.0054]
      shaft_lat_mid: [-0.012, -0.2, -0.007]
      shaft_post_prox: [0, -0.0803, -0.0273]
      soleal_line: [-0.004, -0.11, -0.0211]
      shaft_post_mid: [0.0015, -0.2, -0.0196]
      medial_malleolus: [0.0287, -0.41, -0.0149]

  # Fibula: head below the lateral tibial condyle, thin shaft, lateral malleolus reaching below
  # the medial one.
  fibula_r:
    node: knee_r
    edge: 0.0042
    parts:
      - name: head
        ellipsoid:
          centre: [-0.035, -0.068, -0.0295]
          radii: [0.009, 0.012, 0.0092]
      - name: shaft
        tube:
          path: [[-0.0345, -0.072, -0.029], [-0.0325, -0.12, -0.026], [-0.0305, -0.25, -0.022], [-0.0295, -0.35, -0.021], [-0.0292, -0.39, -0.022]]
          radius: [[0.0075, 0.0075], [0.0056, 0.005], [0.006, 0.0046], [0.0056, 0.005], [0.0075, 0.0062]]
          width: [1, 0, 0]
      - name: lateral_malleolus
        ellipsoid:
          centre: [-0.0295, -0.413, -0.023]
          radii: [0.0072, 0.0185, 0.0105]
    landmarks:
      head: [-0.0442, -0.067, -0.0296]
      shaft_prox: [-0.0381, -0.13, -0.0255]
      shaft_mid: [-0.0368, -0.25, -0.0219]
      lateral_malleolus: [-0.0369, -0.415, -0.023]

  # Foot: talus under the ankle pivot, calcaneus (heel), navicular, cuboid, cuneiforms, five
  # metatarsals and the toes; the sole rests on the floor (world y = 0), toes toward +z.
  foot_r:
    node: ankle_r
    edge: 0.0048
    parts:
      - name: talus_body
        ellipsoid:
          centre: [0, -0.0055, -0.002]
          radii: [0.0155, 0.0165, 0.0205]
          power: [2.3, 2]
      - name: talus_neck_head
        tube:
          path: [[0.0015, -0.008, 0.014], [0.0055, -0.015, 0.034], [0.0085, -0.021, 0.043]]
          radius: [[0.0125, 0.0105], [0.0105, 0.009], [0.012, 0.011]]
          width: [1, 0, 0]
      - name: calcaneus
        tube:
          path: [[-0.0085, -0.045, 0.052], [-0.007, -0.039, 0.026], [-0.004, -0.042, -0.008], [-0.0005, -0.051, -0.036], [0.0005, -0.056, -0.044]]
          radius: [[0.011, 0.012], [0.012, 0.015], [0.013, 0.018], [0.014, 0.0185], [0.013, 0.016]]
          width: [1, 0, 0]
      - name: calcaneal_tuberosity
        ellipsoid:
          centre: [0, -0.066, -0.035]
          radii: [0.014, 0.019, 0.016]
      - name: sustentaculum_tali
        ellipsoid:
          centre: [0.0135, -0.0265, 0.006]
          radii: [0.008, 0.005, 0.01]
      - name: navicular
        ellipsoid:
          centre: [0.015, -0.0275, 0.059]
          radii: [0.0135, 0.0105, 0.0065]
          rotate: [0, -25, 0]
          power: [2.3, 2.3]
      - name: navicular_tuberosity
        ellipsoid:
          centre: [0.0265, -0.0335, 0.0555]
          radii: [0.005, 0.005, 0.005]
      - name: cuboid
        ellipsoid:
          centre: [-0.0185, -0.051, 0.0675]
          radii: [0.011, 0.011, 0.013]
          rotate: [0, -10, 0]
          power: [2.5, 2.5]
      - name: medial_cuneiform
        ellipsoid:
          centre: [0.022, -0.042, 0.0795]
          radii: [0.008, 0.014, 0.01]
          power: [2.4, 2.4]
      - name: intermediate_cuneiform
        ellipsoid:
          centre: [0.0075, -0.0355, 0.076]
          radii: [0.0062, 0.011, 0.008]
          power: [2.4, 2.4]
      - name: lateral_cuneiform
        ellipsoid:
          centre: [-0.0055, -0.039, 0.078]
          radii: [0.0068, 0.011, 0.0095]
          power: [2.4, 2.4]
      - name: hallux
        digit:
          base: [0.024, -0.045, 0.0915]
          direction: [0.0879, -0.4543, 0.8865]
          palmar: [0, -1, 0]
          lengths: [0.0682, 0.03, 0.024]
          flexion: [0, -26, 5]
          radius: [[0.01, 0.0066, 0.0094], [0.008, 0.0056, 0.0068], [0.0068, 0.0044, 0.005]]
          flatness: 0.88
      - name: toe2
        digit:
          base: [0.0075, -0.042, 0.086]
          direction: [-0.0123, -0.3903, 0.9206]
          palmar: [0, -1, 0]
          lengths: [0.0815, 0.026, 0.012, 0.0095]
          flexion: [0, -30, 28, 4]
          radius: [[0.0072, 0.004, 0.006], [0.0048, 0.003, 0.0038], [0.0036, 0.0026, 0.003], [0.003, 0.002, 0.0024]]
          flatness: 0.88
      - name: toe3
        digit:
          base: [-0.0055, -0.045, 0.0845]
          direction: [-0.0396, -0.3802, 0.9241]
          palmar: [0, -1, 0]
          lengths: [0.0758, 0.024, 0.011, 0.009]
          flexion: [0, -28, 28, 4]
          radius: [[0.0068, 0.0038, 0.0058], [0.0046, 0.0029, 0.0036], [0.0034, 0.0025, 0.0029], [0.0029, 0.0019, 0.0023]]
          flatness: 0.88
      - name: toe4
        digit:
          base: [-0.016, -0.0495, 0.0815]
          direction: [-0.0873, -0.3536, 0.9313]
          palmar: [0, -1, 0]
          lengths: [0.0687, 0.022, 0.01, 0.0085]
          flexion: [0, -26, 28, 4]
          radius: [[0.0066, 0.0037, 0.0056], [0.0044, 0.0028, 0.0034], [0.0032, 0.0024, 0.0027], [0.0028, 0.0018, 0.0022]]
          flatness: 0.88
      - name: toe5
        digit:
          base: [-0.0265, -0.055, 0.077]
          direction: [-0.1393, -0.3048, 0.9422]
          palmar: [0, -1, 0]
          lengths: [0.061, 0.02, 0.009, 0.008]
          flexion: [0, -24, 28, 4]
          radius: [[0.007, 0.0036, 0.0054], [0.0042, 0.0027, 0.0032], [0.003, 0.0022, 0.0025], [0.0026, 0.0017, 0.002]]
          flatness: 0.88
      - name: fifth_metatarsal_tuberosity
        ellipsoid:
          centre: [-0.0325, -0.0585, 0.074]
          radii: [0.007, 0.006, 0.008]
      - name: sesamoids
        ellipsoid:
          centre: [0.034, -0.0805, 0.1445]
          radii: [0.004, 0.0045, 0.005]
      - name: sesamoids_lat
        ellipsoid:
          centre: [0.025, -0.0805, 0.1445]
          radii: [0.004, 0.0045, 0.005]
    landmarks:
      calcaneus_post: [-0.0001, -0.0555, -0.0579]
      medial_cuneiform: [0.0302, -0.04, 0.0795]
      first_metatarsal_base: [0.033, -0.0464, 0.0955]
      navicular: [0.0315, -0.0328, 0.0553]
      fifth_metatarsal_base: [-0.0396, -0.0588, 0.0738]
      heel_bottom: [-0.0001, -0.0853, -0.035]
      toe_tip: [0.0354, -0.0789, 0.2051]
