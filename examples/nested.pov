// Nested glass: a glass sphere (ior 1.5) holding water (ior 1.33) holding an air bubble (ior 1.0),
// next to a tinted glass ball with absorption (fade_distance/fade_power) and its coloured shadow.
// Rays entering the nested spheres refract with the ratio of the two media at each surface.
//
// Render:  snell  +Iexamples/nested.pov +Onested.png +W640 +H480 +A0.3
//     or:  povray +Iexamples/nested.pov +Onested.png +W640 +H480 +A0.3 -D
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 16 }

camera {
  location <0.5, 2.4, -6.5>
  right x*image_width/image_height
  look_at <0.3, 1.1, 0>
  angle 44
}

background { rgb <0.7, 0.75, 0.8> }
light_source { <-4, 9, -6> rgb 1 }
light_source { <5, 4, -7> rgb 0.3 shadowless }

#declare Clear = finish { ambient 0 diffuse 0 specular 0.7 roughness 0.004 reflection { 0, 1 fresnel } conserve_energy }

// Glass shell, water inside it, an air bubble inside the water.
sphere { <-0.9, 1.3, 0>, 1.3 pigment { rgbf <0.97, 0.99, 1, 0.97> } finish { Clear } interior { ior 1.5 } }
sphere { <-0.9, 1.3, 0>, 1.12 pigment { rgbf <0.75, 0.9, 1, 0.95> } finish { Clear } interior { ior 1.33 } }
sphere { <-1.2, 1.55, -0.35>, 0.38 pigment { rgbf <1, 1, 1, 1> } finish { Clear } interior { ior 1.0 } }

// Amber glass that darkens with thickness.
sphere {
  <1.8, 0.8, 0.6>, 0.8
  pigment { rgbf <1, 0.7, 0.3, 0.95> }
  finish { Clear }
  interior { ior 1.5 fade_distance 0.9 fade_power 2 fade_color rgb <0.6, 0.25, 0.05> }
}

plane {
  y, 0
  pigment { checker rgb 0.95 rgb <0.15, 0.25, 0.35> scale 0.45 }
  finish { ambient 0.1 diffuse 0.75 }
}
