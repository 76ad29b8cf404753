// Reference scene for scale and translation invariance: a glass sphere, a mirror sphere, a small
// opaque sphere, a checkered floor plane and two lights (one with distance fade), so the picture
// depends on reflection, refraction, shadows and fade. Every length in the scene is multiplied by S
// and every position shifted by T, so the picture must not change with S or T:
//   snell +Itests/stability/ref.pov Declare=S=1e-6 ...   Declare=TX=1e7 Declare=TY=-3e6 ...
// T can also be declared as a vector where the front end allows it; otherwise TX/TY/TZ build it.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

#ifndef (S) #declare S = 1; #end
#ifndef (TX) #declare TX = 0; #end
#ifndef (TY) #declare TY = 0; #end
#ifndef (TZ) #declare TZ = 0; #end
#ifndef (T) #declare T = <TX, TY, TZ>; #end

// A point of the unit-scale scene, moved to where the scaled and shifted scene has it.
#macro At(P) (S*(P) + T) #end

camera {
  location At(<0.6, 2.3, -6.2>)
  right x*image_width/image_height
  look_at At(<0, 0.9, 0>)
  angle 50
}

background { rgb <0.35, 0.5, 0.75> }

light_source { At(<-4.3, 7.1, -5.2>) rgb 1 }
light_source { At(<3.9, 2.7, -2.3>) rgb <0.6, 0.55, 0.4> fade_distance 3.5*S fade_power 2 }

// Glass: refraction with an interior fade.
sphere {
  <-1.25, 1, 0.2>, 1
  pigment { rgbf <0.95, 0.98, 1, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.7 phong_size 60 reflection { 0.02, 0.5 fresnel } conserve_energy }
  interior { ior 1.5 fade_distance 1.6*S fade_power 2 fade_color rgb <0.6, 0.8, 1> }
  scale S translate T
}

// Mirror.
sphere {
  <1.25, 0.9, 0.5>, 0.9
  pigment { rgb <0.1, 0.1, 0.12> }
  finish { ambient 0 diffuse 0.15 specular 0.6 roughness 0.01 reflection 0.8 }
  scale S translate T
}

// Opaque, in front: casts a shadow and is seen in both big spheres.
sphere {
  <0.2, 0.4, -1.4>, 0.4
  pigment { rgb <0.9, 0.3, 0.1> }
  finish { phong 0.5 }
  scale S translate T
}

plane {
  y, 0
  pigment { checker rgb 0.9 rgb 0.25 scale 0.7 translate <0.13, 0, 0.29> }
  scale S translate T
}
