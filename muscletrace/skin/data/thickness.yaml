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
  # the face: the fillers below give the nose, lips, cheeks and ears their volume; over them the
  # skin is thin (nose, eyelids, lips, ears). The face keeps one even thickness elsewhere: a
  # thicker cheek or chin region of its own (1.2-1.3) rimmed its ellipsoid with a fold where the
  # factor fell back, and the lower face read as stacked rolls
  - {name: face, node: head, centre: [0.0, -0.01, 0.09], radii: [0.05, 0.06, 0.04], factor: 1.1}
  - {name: brow_r, node: head, centre: [-0.03, 0.05, 0.105], radii: [0.02, 0.008, 0.01], factor: 1.6}
  - {name: nose, node: head, centre: [0.0, -0.003, 0.127], radii: [0.014, 0.022, 0.014], factor: 0.35, fade: 1.3}
  # (over the closed eyelids only a little thinner: at 0.3 it sank a pit into the middle of each)
  - {name: eye_r, node: head, centre: [-0.031, 0.03, 0.1], radii: [0.013, 0.01, 0.01], factor: 0.7, fade: 1.4}
  - {name: lips, node: head, centre: [0.0, -0.048, 0.112], radii: [0.022, 0.016, 0.01], factor: 0.7}
  - {name: ear_r, node: head, centre: [-0.07, 0.012, -0.006], radii: [0.012, 0.032, 0.019], factor: 0.35, fade: 1.3}
  - {name: crown, node: head, centre: [0.0, 0.12, 0.0], radii: [0.07, 0.04, 0.09], factor: 0.6}
  - {name: neck, node: neck, centre: [0.0, 0.06, 0.0], radii: [0.05, 0.06, 0.05], factor: 1.5}
  - {name: abdomen, node: lumbar, centre: [0.0, 0.02, 0.15], radii: [0.11, 0.09, 0.07], factor: 2.5}
  - {name: flank_r, node: lumbar, centre: [-0.12, 0.0, 0.03], radii: [0.04, 0.07, 0.08], factor: 1.8}
  - {name: buttock_r, node: pelvis, centre: [-0.08, -0.12, -0.11], radii: [0.07, 0.08, 0.05], factor: 1.8}
  - {name: thigh_r, node: hip_r, centre: [0.0, -0.17, 0.0], radii: [0.07, 0.14, 0.07], factor: 1.4}
  - {name: shin_r, node: knee_r, centre: [0.0, -0.22, 0.035], radii: [0.025, 0.15, 0.025], factor: 0.5}
  - {name: kneecap_r, node: knee_r, centre: [0.0, 0.01, 0.05], radii: [0.035, 0.035, 0.025], factor: 0.7}
  - {name: elbow_r, node: elbow_r, centre: [0.0, 0.0, -0.035], radii: [0.025, 0.03, 0.02], factor: 0.6}
  - {name: hand_r, node: wrist_r, centre: [0.03, -0.09, 0.01], radii: [0.05, 0.08, 0.05], factor: 0.5}
  - {name: foot_top_r, node: ankle_r, centre: [0.0, -0.02, 0.1], radii: [0.05, 0.035, 0.1], factor: 0.6}
  - {name: heel_r, node: ankle_r, centre: [0.0, -0.08, -0.01], radii: [0.035, 0.025, 0.045], factor: 1.6}

# Soft-tissue fillers of the rest skin: volumes that are neither muscle nor bone but that the skin
# drapes over: the thoracic and abdominal organs, the pelvic floor and the deep muscles of the
# groin between pubis and femur (without them the rest skin had tunnels through the pelvic outlet
# and the groin, genus 2), the shoulder blades' muscles, the fold under the buttock, the throat
# and the scalenes; on the face the cheeks and jaws (the face mask), the eyeballs, eyelids and
# lower lids, the nasal cartilage, the lips, the chin pad, the floor of the mouth (without it the
# skin folded onto itself under the chin), the tongue, the buccal fat, the ears and the chewing
# muscles (which are not in the muscle set).
# A `hull` filler is the convex hull of bone vertices (optionally only those `above`/`below` a
# bone-local height and those in `front` of a bone-local depth z); an `ellipsoid` filler is given
# like a region, optionally turned by `rotate` [degrees about x, then y, then z]. `_r` fillers
# are mirrored to the left (a hull's `_r` bones become their `_l` twins). Fillers only shape the rest skin: per frame the skin keeps, vertex by
# vertex, the distance to the nearest muscle or bone that it had at rest.
fillers:
  - {name: thorax, hull: [{bone: rib_cage}, {bone: thoracic_spine}]}
  - name: abdomen
    hull: [{bone: rib_cage, below: 0.0}, {bone: lumbar_spine}, {bone: pelvis, above: -0.01}]
  - {name: pelvic_floor, hull: [{bone: pelvis, below: -0.01}]}
  - {name: groin_r, node: pelvis, centre: [-0.098, -0.125, 0.003], radii: [0.02, 0.035, 0.025]}
  # the shoulder blade's own muscles (supraspinatus, infraspinatus, teres), not in the muscle set:
  # the hull of each scapula fills its fossae flush with its spine, and the teres the gap below
  # the back of the deltoid (without them the skin sank into a pit 2-3 cm deep there)
  - {name: rotator_cuff_r, hull: [{bone: scapula_r}]}
  - {name: teres_r, node: clavicle_r, centre: [-0.12, -0.055, -0.125], radii: [0.028, 0.022, 0.02]}
  # the upper hamstrings and adductors under the buttock: the gluteus (with its fat, 1.8) met
  # the thin thigh in a sharp undercut
  - {name: gluteal_fold_r, node: hip_r, centre: [0.0, -0.09, -0.045], radii: [0.05, 0.04, 0.035]}
  - {name: throat, node: neck, centre: [0.0, 0.07, 0.025], radii: [0.035, 0.07, 0.035]}
  - {name: scalene_r, node: neck, centre: [-0.045, 0.03, 0.035], radii: [0.035, 0.045, 0.03]}
  # the cheeks, chewing muscles and lips over the jaws, spanned from ear to chin: without it the
  # skin sank between cheekbone, teeth and jaw and the face read as a skull
  - name: face_mask
    hull: [{bone: skull, below: 0.015, front: 0.0}, {bone: mandible, front: 0.0}]
  - {name: eyeball_r, node: head, centre: [-0.031, 0.03, 0.09], radii: [0.012, 0.012, 0.012]}
  - {name: eyelids_r, node: head, centre: [-0.032, 0.031, 0.0955], radii: [0.022, 0.017, 0.009]}
  - {name: lower_lid_r, node: head, centre: [-0.033, 0.017, 0.097], radii: [0.02, 0.01, 0.009]}
  - {name: nasal_dorsum, node: head, centre: [0.0, 0.003, 0.124], radii: [0.0065, 0.017, 0.0055], rotate: [-37, 0, 0]}
  - {name: nasal_tip, node: head, centre: [0.0, -0.012, 0.131], radii: [0.009, 0.008, 0.008]}
  - {name: nasal_ala_r, node: head, centre: [-0.012, -0.015, 0.119], radii: [0.006, 0.006, 0.008]}
  - {name: upper_lip, node: head, centre: [0.0, -0.041, 0.108], radii: [0.02, 0.011, 0.0085]}
  - {name: lower_lip, node: head, centre: [0.0, -0.059, 0.106], radii: [0.018, 0.0075, 0.0075]}
  - {name: mentalis, node: head, centre: [0.0, -0.081, 0.099], radii: [0.016, 0.012, 0.006]}
  - {name: mouth_floor, node: head, centre: [0.0, -0.083, 0.06], radii: [0.032, 0.012, 0.032]}
  - {name: tongue, node: head, centre: [0.0, -0.045, 0.06], radii: [0.028, 0.016, 0.042]}
  - {name: buccal_r, node: head, centre: [-0.041, -0.03, 0.066], radii: [0.008, 0.02, 0.022]}
  - {name: masseter_r, node: head, centre: [-0.053, -0.035, 0.027], radii: [0.0065, 0.028, 0.02], rotate: [-10, 0, 0]}
  - {name: temporalis_r, node: head, centre: [-0.059, 0.035, 0.045], radii: [0.007, 0.024, 0.022]}
  - {name: ear_r, node: head, centre: [-0.069, 0.012, -0.006], radii: [0.008, 0.03, 0.017], rotate: [-15, 0, 0]}
  - {name: tragus_r, node: head, centre: [-0.063, 0.01, 0.012], radii: [0.006, 0.009, 0.007]}

# Where the rest skin keeps the tissue's fine relief: the whole-body closing (which spans hollows
# up to about 3 cm wide) fades out inside these ellipsoids, given like regions without a factor,
# and only their body part's own closing applies there (PARTS in rest.py).
relief:
  - {name: face, node: head, centre: [0.0, 0.0, 0.06], radii: [0.085, 0.09, 0.075], fade: 1.25}

# Parts thinner than the coarse resolution's 2 cm marching-cubes grid (a hand is 3 cm thick): at
# that resolution the surface is meshed `thin_dilation` (rest.py) further out inside these
# ellipsoids, given like relief regions, and the relaxation puts the vertices back on the skin;
# without it the coarse skin ended at the wrists and left the toes out.
thin:
  - {name: hand_r, node: wrist_r, centre: [0.029, -0.078, 0.007], radii: [0.045, 0.09, 0.05], fade: 1.3}
  - {name: toes_r, node: ankle_r, centre: [0.0, -0.07, 0.163], radii: [0.045, 0.02, 0.05], fade: 1.3}
