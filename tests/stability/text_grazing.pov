// Hard cases for text that POV-Ray gets right: a word seen exactly edge-on (rays parallel
// to its caps), a thick word seen straight along its depth (rays parallel to the walls),
// a flat word lying on the floor seen at a grazing angle, and letters standing on the floor
// so that their bottom walls touch it. A stability case, compared with POV-Ray like an
// oracle scene.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 0.35, -6> look_at <1.5, 0.3, 0> angle 50 }
light_source { <-3.1, 6.3, -7.7> rgb 1 }
light_source { <4.1, 0.9, -5.3> rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.4 scale 0.5 } }
// edge-on: its caps face +-x, the camera looks along z at its walls and edges
text { ttf "timrom.ttf" "Edge" 0.25, 0 pigment { rgb <0.9, 0.5, 0.2> }
  rotate y * -90 translate <-0.4, 0.2, -1> }
// along the depth: the camera sees only the front cap and no wall
text { ttf "cyrvetic.ttf" "Deep" 4, 0 pigment { rgb <0.3, 0.6, 1> }
  scale 0.5 translate <0.6, 0.9, 0> }
// flat on the floor, seen from 0.35 above at a long distance
text { ttf "crystal.ttf" "FLAT" 0.02, 0 pigment { rgb <0.4, 0.95, 0.4> }
  rotate x * 90 scale 0.8 translate <1.2, 0.021, 2> }
// standing on the floor: the bottom walls lie in its plane
text { ttf "timrom.ttf" "Lh" 0.3, 0 pigment { rgb 0.95 }
  scale 0.5 translate <2.8, 0, -1.5> }
