# Muscle anatomy of the default body (right side and central muscles; `_r` muscles are mirrored to
# `_l`). Sources for attachment sites: Gray's Anatomy (41st ed.) and the OpenSim arm26 / gait2392
# models (attachment sites and length changes were checked against them, not copied).
#
# Sites: "bone.landmark" (landmarks of body/data/bones.yaml) or {bone, at: [x, y, z] | landmark,
# offset: [dx, dy, dz]}; metres in the bone's frame (origin at its joint centre, axes parallel to
# the world's at zero pose: +Y up, +Z forward, +X to the character's left).
#
# Keys:
#   shape       fan | fusiform | bicipital | tricipital
#   origin      fusiform: one site; fan: a polyline of sites the fibres spread along
#   heads       bicipital/tricipital: per head {name, origin, via, radius, tendon}
#   via         common via sites (after the heads), in order from origin to insertion;
#               a via with `wrap: [dx, dy, dz]` is one-sided: it only pushes the path outwards
#               along that bone-local direction (the muscle wraps round a joint when it flexes)
#   via_lines   fan: polylines of via sites, each spread across the fibres like the origin
#   insertion   one site (fan: a site or a polyline)
#   tendon      [origin, insertion] tendon length, fraction of the rest path length (fixed length)
#   radius      rest belly semi-axes [width, depth] in metres at k = 1 (fan: `thickness`)
#   normal      rest-pose direction of the section's depth axis (fan: the sheet's outer side)
#   peak        belly fraction (from the origin) of the widest section; merge: where heads join
muscles:
  # ---------------------------------------------------------------- shoulder and chest
  deltoid_r:
    shape: fan
    group: shoulder
    fibres: 7
    origin: [clavicle_r.mid, clavicle_r.lateral, scapula_r.acromion, scapula_r.spine_mid]
    via_lines:  # over the humeral head, one-sided: the deltoid drapes over it
      - - {bone: humerus_r, at: [0.012, 0.0, 0.045], wrap: radial}
        - {bone: humerus_r, at: [-0.03, 0.01, 0.035], wrap: radial}
        - {bone: humerus_r, at: [-0.047, 0.005, -0.005], wrap: radial}
        - {bone: humerus_r, at: [-0.028, 0.008, -0.042], wrap: radial}
    insertion: humerus_r.deltoid_tuberosity
    tendon: [0.04, 0.1]
    thickness: 0.014
    tendon_radius: 0.002
    normal: [-1, 0.3, 0]
    peak: 0.35
  pectoralis_major_r:
    shape: fan
    group: chest
    fibres: 7
    origin: [clavicle_r.mid, clavicle_r.medial, rib_cage.manubrium_top, rib_cage.sternum_mid,
             rib_cage.xiphoid, rib_cage.costal_6_r]
    via_lines:
      - - {bone: rib_cage, at: [-0.075, 0.245, 0.165]}
        - {bone: rib_cage, at: [-0.08, 0.2, 0.175]}
        - {bone: rib_cage, at: [-0.085, 0.15, 0.165]}
        - {bone: rib_cage, at: [-0.1, 0.11, 0.14]}
    insertion: [humerus_r.bicipital_groove_bottom, humerus_r.bicipital_groove_top]
    tendon: [0.03, 0.12]
    thickness: 0.013
    tendon_radius: 0.002
    normal: [0, 0, 1]
    peak: 0.4
  latissimus_dorsi_r:
    shape: fan
    group: back
    fibres: 7
    origin: [thoracic_spine.t7_spinous, thoracic_spine.t12_spinous, lumbar_spine.l3_spinous,
             lumbar_spine.thoracolumbar_fascia, pelvis.iliac_crest_post_r]
    via_lines:
      - - {bone: rib_cage, at: [-0.12, 0.14, -0.07]}
        - {bone: rib_cage, at: [-0.14, 0.06, -0.05]}
        - {bone: rib_cage, at: [-0.15, 0.0, -0.02]}
    insertion: humerus_r.lesser_tubercle
    tendon: [0.06, 0.1]
    thickness: 0.008
    tendon_radius: 0.002
    normal: [-0.3, 0, -1]
    peak: 0.5
  trapezius_r:
    shape: fan
    group: back
    fibres: 7
    origin: [skull.occipital_protuberance, cervical_spine.c7_spinous, thoracic_spine.t3_spinous,
             thoracic_spine.t7_spinous, thoracic_spine.t12_spinous]
    insertion: [clavicle_r.lateral, scapula_r.acromion, scapula_r.spine_mid, scapula_r.spine_root]
    tendon: [0.04, 0.04]
    thickness: 0.008
    tendon_radius: 0.002
    normal: [0, 0.2, -1]
    peak: 0.5
  # ---------------------------------------------------------------- arm
  biceps_brachii_r:
    shape: bicipital
    group: arm
    heads:
      - name: long
        origin: scapula_r.supraglenoid
        via: [{bone: humerus_r, at: [0.0, 0.018, 0.024]}, humerus_r.bicipital_groove_top,
              humerus_r.bicipital_groove_bottom]
        radius: [0.016, 0.014]
        tendon: [0.3, 0.12]
      - name: short
        origin: scapula_r.coracoid
        via: [{bone: humerus_r, at: shaft_ant_mid, offset: [0.012, 0.06, 0.02]}]
        radius: [0.015, 0.013]
        tendon: [0.2, 0.12]
    via:
      - {bone: humerus_r, at: shaft_ant_mid, offset: [0.0, 0.0, 0.026]}
      - {bone: humerus_r, at: trochlea_ant, offset: [0.0, 0.03, 0.02], wrap: [0, 0, 1]}
    insertion: radius_r.tuberosity
    normal: [0, 0, 1]
    peak: 0.55
    merge: 0.45
    aspect: 1.15
    tendon_radius: 0.003
  triceps_brachii_r:
    shape: tricipital
    group: arm
    heads:
      - name: long
        origin: scapula_r.infraglenoid
        via: [{bone: humerus_r, at: shaft_post_prox, offset: [0.005, -0.02, -0.03]}]
        radius: [0.016, 0.014]
        tendon: [0.08, 0.15]
      - name: lateral
        origin: humerus_r.shaft_post_prox
        via: [{bone: humerus_r, at: shaft_post_mid, offset: [-0.012, 0.03, -0.018]}]
        radius: [0.016, 0.012]
        tendon: [0.04, 0.2]
      - name: medial
        origin: humerus_r.shaft_post_mid
        via: []
        radius: [0.013, 0.01]
        tendon: [0.03, 0.3]
    via:
      - {bone: humerus_r, at: shaft_post_distal, offset: [0.0, 0.0, -0.018]}
      - {bone: humerus_r, at: olecranon_fossa, offset: [0.0, 0.0, -0.02], wrap: [0, 0, -1]}
    insertion: ulna_r.olecranon
    normal: [0, 0, -1]
    peak: 0.5
    merge: 0.5
    aspect: 1.3
    tendon_radius: 0.004
  brachialis_r:
    shape: fusiform
    group: arm
    origin: humerus_r.shaft_ant_mid
    via:
      - {bone: humerus_r, at: shaft_ant_distal, offset: [0.0, 0.0, 0.012]}
      - {bone: humerus_r, at: trochlea_ant, offset: [0.0, 0.01, 0.012], wrap: [0, 0, 1]}
    insertion: ulna_r.tuberosity
    tendon: [0.04, 0.12]
    radius: [0.019, 0.011]
    normal: [0, 0, 1]
    peak: 0.55
  brachioradialis_r:
    shape: fusiform
    group: forearm
    origin: humerus_r.lateral_supracondylar_ridge
    via:
      - {bone: humerus_r, at: lateral_epicondyle, offset: [-0.01, 0.01, 0.025], wrap: [-0.4, 0, 1]}
      - {bone: radius_r, at: shaft_lat_mid, offset: [-0.012, 0.0, 0.006]}
    insertion: radius_r.styloid
    tendon: [0.04, 0.4]
    radius: [0.012, 0.01]
    normal: [-0.6, 0, 1]
    peak: 0.35
  forearm_flexors_r:
    shape: fusiform
    group: forearm
    origin: humerus_r.medial_epicondyle
    via: [{bone: ulna_r, at: shaft_post_mid, offset: [0.012, 0.03, 0.022]}]
    insertion: hand_r.palm_base
    tendon: [0.05, 0.38]
    radius: [0.018, 0.012]
    normal: [0.7, 0, 0.7]
    peak: 0.35
  forearm_extensors_r:
    shape: fusiform
    group: forearm
    origin: humerus_r.lateral_epicondyle
    via: [{bone: radius_r, at: shaft_lat_mid, offset: [-0.006, 0.03, -0.014]}]
    insertion: hand_r.dorsum_base
    tendon: [0.05, 0.38]
    radius: [0.016, 0.011]
    normal: [-0.7, 0, -0.7]
    peak: 0.35
  # ---------------------------------------------------------------- trunk and neck
  rectus_abdominis_r:
    shape: fusiform
    group: abdomen
    origin: pelvis.pubic_tubercle_r
    via:
      - {bone: lumbar_spine, at: [-0.04, -0.02, 0.16]}
      - {bone: lumbar_spine, at: [-0.045, 0.1, 0.165]}
    insertion: rib_cage.costal_6_r
    tendon: [0.04, 0.03]
    radius: [0.036, 0.008]
    tendon_radius: 0.003
    normal: [0, 0, 1]
    peak: 0.55
  external_oblique_r:
    shape: fan
    group: abdomen
    fibres: 5
    origin: [rib_cage.rib5_lat_r, rib_cage.rib8_lat_r, rib_cage.rib10_lat_r]
    via_lines:
      - - {bone: lumbar_spine, at: [-0.1, 0.14, 0.14]}
        - {bone: lumbar_spine, at: [-0.13, 0.07, 0.1]}
        - {bone: lumbar_spine, at: [-0.145, 0.0, 0.05]}
    insertion: [{bone: pelvis, at: pubic_tubercle_r, offset: [-0.03, 0.06, 0.02]}, pelvis.asis_r,
                pelvis.iliac_crest_mid_r]
    tendon: [0.03, 0.15]
    thickness: 0.008
    tendon_radius: 0.0015
    normal: [-1, 0, 0.4]
    peak: 0.4
  sternocleidomastoid_r:
    shape: fusiform
    group: neck
    origin: rib_cage.manubrium_top
    via: [{bone: cervical_spine, at: [-0.035, 0.08, 0.06]}]
    insertion: skull.mastoid_r
    tendon: [0.08, 0.05]
    radius: [0.012, 0.008]
    normal: [-0.5, 0, 1]
    peak: 0.45
  # ---------------------------------------------------------------- hip and thigh
  gluteus_maximus_r:
    shape: fan
    group: hip
    fibres: 7
    origin: [pelvis.iliac_crest_post_r, pelvis.sacrum_post, pelvis.coccyx]
    via_lines:
      - - {bone: pelvis, at: [-0.11, -0.02, -0.11]}
        - {bone: pelvis, at: [-0.09, -0.09, -0.12]}
        - {bone: pelvis, at: [-0.07, -0.15, -0.1]}
    insertion: [{bone: femur_r, at: greater_trochanter, offset: [-0.01, -0.02, -0.01]},
                femur_r.gluteal_tuberosity]
    tendon: [0.03, 0.12]
    thickness: 0.03
    tendon_radius: 0.003
    normal: [-0.3, 0, -1]
    peak: 0.45
  rectus_femoris_r:
    shape: fusiform
    group: thigh
    origin: pelvis.aiis_r
    via:
      - {bone: femur_r, at: shaft_ant_prox, offset: [0.0, 0.0, 0.035]}
      - {bone: femur_r, at: shaft_ant_mid, offset: [0.0, 0.0, 0.04]}
      - {bone: femur_r, at: patellar_groove, offset: [0.0, 0.05, 0.02], wrap: [0, 0, 1]}
    insertion: patella_r.superior
    tendon: [0.1, 0.12]
    radius: [0.021, 0.016]
    normal: [0, 0, 1]
    peak: 0.5
  vastus_lateralis_r:
    shape: fusiform
    group: thigh
    origin: femur_r.greater_trochanter
    via:
      - {bone: femur_r, at: shaft_lat_mid, offset: [-0.02, 0.0, 0.012]}
      - {bone: femur_r, at: lateral_epicondyle, offset: [0.0, 0.06, 0.025], wrap: [0, 0, 1]}
    insertion: {bone: patella_r, at: superior, offset: [-0.012, 0.0, 0.0]}
    tendon: [0.06, 0.1]
    radius: [0.026, 0.019]
    normal: [-1, 0, 0.3]
    peak: 0.5
  vastus_medialis_r:
    shape: fusiform
    group: thigh
    origin: femur_r.intertrochanteric_ant
    via:
      - {bone: femur_r, at: shaft_med_mid, offset: [0.016, 0.0, 0.01]}
      - {bone: femur_r, at: medial_epicondyle, offset: [0.0, 0.06, 0.025], wrap: [0, 0, 1]}
    insertion: {bone: patella_r, at: superior, offset: [0.012, 0.0, 0.0]}
    tendon: [0.05, 0.05]
    radius: [0.022, 0.02]
    normal: [1, 0, 0.4]
    peak: 0.72
  sartorius_r:
    shape: fusiform
    group: thigh
    origin: pelvis.asis_r
    via:
      - {bone: femur_r, at: shaft_med_mid, offset: [0.018, 0.06, 0.03]}
      - {bone: femur_r, at: medial_epicondyle, offset: [0.01, 0.0, -0.01], wrap: [0.5, 0, -1]}
    insertion: tibia_r.pes_anserinus
    tendon: [0.02, 0.1]
    radius: [0.014, 0.005]
    normal: [0.6, 0, 0.8]
    peak: 0.45
  biceps_femoris_r:
    shape: bicipital
    group: thigh
    heads:
      - name: long
        origin: pelvis.ischial_tuberosity_r
        via: [{bone: femur_r, at: linea_aspera_mid, offset: [-0.005, 0.04, -0.035]}]
        radius: [0.018, 0.016]
        tendon: [0.1, 0.15]
      - name: short
        origin: femur_r.linea_aspera_mid
        via: []
        radius: [0.014, 0.01]
        tendon: [0.04, 0.2]
    via:
      - {bone: femur_r, at: lateral_condyle_post, offset: [-0.01, 0.03, -0.025], wrap: [0, 0, -1]}
    insertion: fibula_r.head
    normal: [-0.4, 0, -1]
    peak: 0.5
    merge: 0.6
    aspect: 1.1
    tendon_radius: 0.003
  semitendinosus_r:
    shape: fusiform
    group: thigh
    origin: pelvis.ischial_tuberosity_r
    via:
      - {bone: femur_r, at: linea_aspera_mid, offset: [0.02, 0.0, -0.04]}
      - {bone: femur_r, at: medial_condyle_post, offset: [0.005, 0.02, -0.02], wrap: [0, 0, -1]}
    insertion: tibia_r.pes_anserinus
    tendon: [0.05, 0.35]
    radius: [0.017, 0.015]
    normal: [0.4, 0, -1]
    peak: 0.4
  # ---------------------------------------------------------------- lower leg
  gastrocnemius_r:
    shape: bicipital
    group: calf
    heads:
      - name: medial
        origin: femur_r.medial_condyle_post
        via: [{bone: tibia_r, at: shaft_post_prox, offset: [0.02, 0.0, -0.03]}]
        radius: [0.022, 0.015]
        tendon: [0.05, 0.45]
      - name: lateral
        origin: femur_r.lateral_condyle_post
        via: [{bone: tibia_r, at: shaft_post_prox, offset: [-0.02, 0.0, -0.028]}]
        radius: [0.019, 0.013]
        tendon: [0.05, 0.45]
    via:
      - {bone: tibia_r, at: shaft_post_mid, offset: [0.0, 0.03, -0.035]}
    insertion: foot_r.calcaneus_post
    normal: [0, 0, -1]
    peak: 0.45
    merge: 0.5
    aspect: 1.4
    tendon_radius: 0.004
  soleus_r:
    shape: fusiform
    group: calf
    origin: tibia_r.soleal_line
    via: [{bone: tibia_r, at: shaft_post_mid, offset: [0.0, 0.0, -0.02]}]
    insertion: foot_r.calcaneus_post
    tendon: [0.04, 0.35]
    radius: [0.03, 0.012]
    normal: [0, 0, -1]
    peak: 0.5
  tibialis_anterior_r:
    shape: fusiform
    group: calf
    origin: tibia_r.shaft_ant_lat_prox
    via:
      - {bone: tibia_r, at: shaft_lat_mid, offset: [-0.005, 0.0, 0.015]}
      - {bone: tibia_r, at: medial_malleolus, offset: [-0.015, 0.05, 0.025], wrap: [0, 0, 1]}
      # under the extensor retinaculum: the tendon crosses the front of the ankle about 9 mm
      # from the talus (without it the tendon bowstrings 3 cm in front of the joint)
      - {bone: foot_r, at: navicular, offset: [-0.0195, 0.0378, -0.0293]}
    insertion: foot_r.medial_cuneiform
    tendon: [0.03, 0.4]
    radius: [0.013, 0.012]
    normal: [-0.5, 0, 1]
    peak: 0.4
