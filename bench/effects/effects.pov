// One base scene; Declare=FX=<name code> switches one effect on (or leaves
// its coefficient present but zero: the "dead" variants). See run.py.
#version 3.7;
#ifndef (FX) #declare FX = 0; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height }

// 1 shadows (a real light), 2 area light 4x4, 3 dead area light 1x1
light_source { <-5, 8, -6>, rgb 1
  #if (FX != 1 & FX != 2 & FX != 3) shadowless #end
  #if (FX = 2) area_light <2, 0, 0>, <0, 0, 2>, 4, 4 #end
  #if (FX = 3) area_light <2, 0, 0>, <0, 0, 2>, 1, 1 #end
}
background { rgb <0.2, 0.3, 0.5> }

#declare F = finish {
  ambient 0.15 diffuse 0.7
  #switch (FX)
    #case (4)  reflection 0.4 #break                       // reflection
    #case (5)  reflection 0 #break                         // dead reflection
    #case (6)  reflection { 0, 1 fresnel } #break          // fresnel reflection
    #case (8)  phong 0.8 phong_size 60 #break              // highlights
    #case (9)  phong 0 specular 0 #break                   // dead highlights
    #case (10) specular 0.6 roughness 0.01 #break          // specular
    #case (11) metallic 1 phong 0.8 #break                 // metallic highlights
    #case (12) brilliance 3 #break                         // brilliance != 1
  #end
}
#declare P = pigment {
  #switch (FX)
    #case (13) rgbf <0.9, 0.95, 1, 0.8> #break             // refraction (with ior below)
    #case (14) rgbf <0.9, 0.95, 1, 0> #break               // dead filter
    #case (15) rgbt <0.9, 0.95, 1, 0.6> #break             // transmission at ior 1
    #case (16) rgbt <0.9, 0.95, 1, 0> #break               // dead transmit
    #case (17) rgbf <0.9, 0.95, 1, 0.8> #break             // interior fade
    #else rgb <0.9, 0.5, 0.3>
  #end
}
#declare I = interior {
  #if (FX = 13 | FX = 14 | FX = 6) ior 1.5 #end
  #if (FX = 17) ior 1.5 fade_distance 1 fade_power 2 fade_color <0.2, 0.6, 0.9> #end
}
plane { y, 0 pigment { checker rgb 0.9, rgb 0.3 } finish { ambient 0.15 diffuse 0.7 } }
#declare K = 0;
#while (K < 9)
  sphere { <mod(K, 3) * 1.6 - 1.6, 0.6, div(K, 3) * 1.6 - 0.8>, 0.6
    texture { pigment { P } finish { F } } interior { I } }
  #declare K = K + 1;
#end
