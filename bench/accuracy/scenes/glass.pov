// Glass with deep recursion: nested glass spheres between two facing mirrors
// (one behind the camera), so rays bounce until max_trace_level or
// adc_bailout stops them. Knobs: MTL (max_trace_level), BAIL (adc_bailout);
// not declared, POV-Ray's defaults 5 and 1/255.
#version 3.7;
#ifndef (MTL) #declare MTL = 5; #end
#ifndef (BAIL) #declare BAIL = 1/255; #end
global_settings { assumed_gamma 1.0 max_trace_level MTL adc_bailout BAIL }
camera { location <0, 2, -7> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height }
light_source { <-4, 8, -6>, rgb 1 }
light_source { <5, 6, -3>, rgb 0.5 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { checker rgb 0.9, rgb <0.2, 0.2, 0.25> } finish { reflection 0.2 } }
plane { z, 4 pigment { rgb 0.8 } finish { reflection 0.8 ambient 0 diffuse 0.2 } }
plane { z, -9 pigment { rgb 0.8 } finish { reflection 0.8 ambient 0 diffuse 0.2 } }
#declare Glass = material {
  texture { pigment { rgbf <0.95, 0.98, 1, 0.95> } finish { ambient 0 diffuse 0 phong 0.8 reflection { 0, 1 fresnel } conserve_energy } }
  interior { ior 1.5 }
}
sphere { <-1.3, 1, 0>, 1 material { Glass } }
sphere { <-1.3, 1, 0>, 0.6 material { texture { pigment { rgbf <0.8, 0.9, 1, 0.9> } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel } conserve_energy } } interior { ior 1.33 } } }
sphere { <1.2, 1, 0.5>, 1 pigment { rgb 0.9 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
sphere { <0.1, 0.35, -1.4>, 0.35 material { Glass } }
