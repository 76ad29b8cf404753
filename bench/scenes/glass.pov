// bench copy of examples/glass.pov (commit 9049c49), frozen so that
// benchmark figures stay comparable when the example is retouched.
// Three clear spheres side by side over a checkered floor: water (ior 1.33), glass (ior 1.5) and
// diamond (ior 2.42). The denser the sphere, the smaller and more inverted the floor seen through
// it. Each has Fresnel reflection with conserve_energy, so the rims mirror the sky.
//
// Render:  snell  +Iexamples/glass.pov +Oglass.png +W640 +H480 +A0.3
//     or:  povray +Iexamples/glass.pov +Oglass.png +W640 +H480 +A0.3 -D
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera {
  location <0, 3.2, -8.6>
  right x*image_width/image_height
  look_at <0, 0.7, 0>
  angle 46
}

background { rgb <0.45, 0.6, 0.85> }
light_source { <-5, 10, -8> rgb 1 }
light_source { <6, 7, -3> rgb 0.35 shadowless }

#declare Clear = texture {
  pigment { rgbf <0.98, 0.99, 1, 0.97> }
  finish { ambient 0 diffuse 0 specular 0.8 roughness 0.003 reflection { 0, 1 fresnel } conserve_energy }
}

sphere { <-2.4, 1, 0>, 1 texture { Clear } interior { ior 1.33 } }   // water
sphere { < 0.0, 1, 0>, 1 texture { Clear } interior { ior 1.5 } }    // glass
sphere { < 2.4, 1, 0>, 1 texture { Clear } interior { ior 2.42 } }   // diamond

plane {
  y, 0
  pigment { checker rgb <0.95, 0.8, 0.2> rgb <0.1, 0.2, 0.55> scale 0.75 }
  finish { ambient 0.08 diffuse 0.8 }
}
