// Small hard highlights on spheres: antialiasing of highlights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -8> look_at <0, 1, 0> angle 45 right x*image_width/image_height }
light_source { <-10, 10, -10>, rgb 1 }
light_source { <10, 5, -10>, rgb 0.6 }
background { rgb 0.05 }
#declare I = 0;
#while (I < 5)
  sphere { <-3 + I*1.5, 1, 0>, 0.6
    pigment { rgb <0.2 + I*0.15, 0.3, 0.9 - I*0.15> }
    finish { phong 0.9 phong_size 200 + I*300 specular 0.6 roughness 0.002 } }
  #declare I = I + 1;
#end
