# The default scene: an anatomy-museum photo studio. A dark grey cyclorama (floor curving up into a
# back wall behind the body as the camera sees it), a large warm key softbox, a cool low fill, two
# high rim lights that separate the red muscles from the backdrop, and a dim procedural studio
# environment. Colours are linear Rec.709, 0..1. See muscletrace/render/config.py for the schema.
muscletrace_scene: 1
name: studio

camera:
  framing: motion        # fit the body over the whole motion (a steady camera for the sequence)
  azimuth: 28            # degrees about +Y from the front (+Z) toward the body's left (+X)
  elevation: 6
  fov: 30                # vertical field of view, degrees
  margin: 0.05           # free border, fraction of the frame height

environment:
  type: studio
  intensity: 0.35

lights:                  # azimuth relative to the camera's; aimed at the subject's centre
  - {name: key,  azimuth: -50, elevation: 38, distance: 2.8, size: [1.6, 1.2], intensity: 10.0,
     color: [1.0, 0.94, 0.86]}
  - {name: fill, azimuth: 65,  elevation: 12, distance: 3.2, size: [1.6, 1.6], intensity: 1.2,
     color: [0.82, 0.9, 1.0]}
  - {name: rim_left,  azimuth: 140,  elevation: 55, distance: 2.4, size: [0.5, 1.6],
     intensity: 9.0, color: [1.0, 0.97, 0.95]}
  - {name: rim_right, azimuth: -140, elevation: 55, distance: 2.4, size: [0.5, 1.6],
     intensity: 6.0, color: [0.9, 0.95, 1.0]}

floor:
  type: cyclorama
  color: [0.13, 0.13, 0.14]
  roughness: 0.55

materials:
  muscle: {color: [0.30, 0.04, 0.035], roughness: 0.38, specular: 0.55, anisotropic: 0.85,
           sheen: 0.5, sheen_tint: 0.8, clearcoat: 0.12, clearcoat_gloss: 0.55}
                         # deep red belly, satin sheen streaked across the fibres, a little wet
  tendon: {color: [0.80, 0.77, 0.70], roughness: 0.3, specular: 0.6, anisotropic: 0.6,
           clearcoat: 0.3, clearcoat_gloss: 0.7}          # pearly white
  bone:   {color: [0.74, 0.67, 0.52], roughness: 0.65, specular: 0.3}      # ivory
  skin:   {color: [0.58, 0.38, 0.29], roughness: 0.5, specular: 0.35, sheen: 0.3}
  prop:   {color: [0.42, 0.2, 0.07], roughness: 0.35, specular: 0.5, clearcoat: 0.9,
           clearcoat_gloss: 0.85}                          # lacquered honey-coloured oak (nunchaku)
  prop_metal: {color: [0.62, 0.62, 0.64], metallic: 1.0, roughness: 0.25}   # steel chain

looks:
  xray:
    skin: {opacity: 0.25}
    muscle: {opacity: 0.55}

integrator:
  max_depth: 8
