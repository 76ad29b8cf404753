// Nested glass: a glass ball holding a water ball holding an air bubble,
// beside a diamond, over a checkered floor. Rays cross up to six
// surfaces, with total internal reflection in the diamond, so this is the
// refraction-heavy scene of the set.
//
// Render:  povray +Ibench/scenes/nested.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/nested.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera {
  location <0, 2.5, -7>
  right x*image_width/image_height
  look_at <0, 1, 0>
  angle 45
}
background { rgb <0.4, 0.55, 0.8> }
light_source { <-4, 8, -6> rgb 1 }
light_source { <5, 6, -2> rgb 0.3 }

plane {
  y, 0
  pigment { checker rgb <0.9, 0.75, 0.2> rgb <0.1, 0.15, 0.5> scale 0.6 }
  finish { ambient 0.08 diffuse 0.8 }
}

#declare Clear = finish { ambient 0 diffuse 0 specular 0.6 roughness 0.005 reflection { 0.05, 1 fresnel } conserve_energy }

sphere { <-1.2, 1.3, 0>, 1.3
  pigment { rgbf <0.97, 1, 0.98, 0.95> } finish { Clear } interior { ior 1.5 } }
sphere { <-1.2, 1.3, 0>, 0.9
  pigment { rgbf <0.9, 0.95, 1, 0.95> } finish { Clear } interior { ior 1.33 } }
sphere { <-1.2, 1.3, 0>, 0.35
  pigment { rgbf <1, 1, 1, 1> } finish { Clear } interior { ior 1.0 } }
sphere { <1.6, 0.8, -0.5>, 0.8
  pigment { rgbf <1, 1, 1, 0.98> } finish { Clear } interior { ior 2.42 } }
