# Collision capsules of the default body: a coarse stand-in for its soft tissue (k = 1.5 build),
# used to keep props off the body and to check that motions never pass a limb through the body.
# Read by muscletrace/body/capsules.py.
#
# Each capsule is a segment `a`..`b` with a `radius` (metres), riding on a skeleton `node`. The end
# points are world coordinates in the zero pose (+Y up, facing +Z, left = +X), so they read like
# the joint centres of skeleton.yaml. Right-side capsules (names ending `_r`) are mirrored to the
# left. `group` names the body part (torso, head, arm_r, leg_r, ...): capsules of one group touch
# by design and are never checked against each other, nor are the capsule pairs listed as
# `neighbours` (they meet at a joint: the shoulder, the hip, the neck). Every other pair must stay
# apart in every pose, apart from the soft tissue's give.

capsules:
  pelvis:      {node: pelvis, a: [-0.07, 0.93, -0.01], b: [0.07, 0.93, -0.01], radius: 0.11, group: torso}
  abdomen:     {node: lumbar, a: [-0.06, 1.10, 0.0], b: [0.06, 1.10, 0.0], radius: 0.11, group: torso}
  chest_low:   {node: thorax, a: [-0.065, 1.25, -0.01], b: [0.065, 1.25, -0.01], radius: 0.12, group: torso}
  chest_high:  {node: thorax, a: [-0.07, 1.37, -0.025], b: [0.07, 1.37, -0.025], radius: 0.11, group: torso}
  neck:        {node: neck, a: [0.0, 1.46, -0.03], b: [0.0, 1.58, -0.02], radius: 0.055, group: head}
  head:        {node: head, a: [0.0, 1.64, 0.005], b: [0.0, 1.72, -0.005], radius: 0.095, group: head}
  upper_arm_r: {node: shoulder_r, a: [-0.19, 1.40, -0.01], b: [-0.20, 1.12, -0.01], radius: 0.05, group: arm_r}
  forearm_r:   {node: elbow_r, a: [-0.20, 1.09, -0.005], b: [-0.205, 0.865, 0.0], radius: 0.04, group: arm_r}
  hand_r:      {node: wrist_r, a: [-0.198, 0.83, 0.005], b: [-0.19, 0.74, 0.01], radius: 0.033, group: arm_r}
  thigh_r:     {node: hip_r, a: [-0.087, 0.86, 0.0], b: [-0.092, 0.52, 0.004], radius: 0.075, group: leg_r}
  shank_r:     {node: knee_r, a: [-0.092, 0.48, 0.0], b: [-0.094, 0.11, -0.01], radius: 0.05, group: leg_r}
  foot_r:      {node: ankle_r, a: [-0.094, 0.04, -0.03], b: [-0.10, 0.035, 0.14], radius: 0.035, group: leg_r}

# capsule pairs that meet at a joint (right side; the left is mirrored)
neighbours:
  - [neck, chest_high]
  - [upper_arm_r, chest_high]
  - [upper_arm_r, chest_low]
  - [upper_arm_r, neck]
  - [thigh_r, pelvis]
