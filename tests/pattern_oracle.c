/* pattern_oracle.c — manual check of render/pattern.c against live POV-Ray 3.7 (not run by make check).
 *
 * Renders each case with povray (orthographic view of a plane, finish { ambient 1 diffuse 0 },
 * assumed_gamma 1, 128x128, no AA), reads the PNG back through oiiotool (PPM), samples prt's
 * pigment at the same pixel centres, sRGB-encodes it and reports the largest byte difference.
 * Build and run from a scratch directory (it writes o.pov/o.png/o.ppm/s.* there):
 *   gcc -std=c11 -O2 -I/path/to/prt tests/pattern_oracle.c render/noise.c render/pattern.c \
 *       render/colormap.c render/xform.c -lm -o pattern_oracle && ./pattern_oracle [name-filter]
 */
#include "render/pattern.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
static int enc(double v){ if(v<0)v=0; if(v>1)v=1; double s = v<=0.0031308? 12.92*v : 1.055*pow(v,1/2.4)-0.055; return (int)floor(s*255+0.5);}
typedef struct Case { const char *name; char plane; double S, cx, cy; const char *sdl; void (*setup)(RtPigmentPattern*, Xform*, int*, RtWarp*, int*); } Case;
static RtBlendEntry gray[2]={{0,{0,0,0,0,0}},{1,{1,1,1,0,0}}};
#define SETUP(nm) static void nm(RtPigmentPattern *pp, Xform *xf, int *usexf, RtWarp *w, int *nw)
#define K(k) rt_pattern_init(&pp->pat,k)
#define TURB(tv) do{ w[*nw].kind=RT_WARP_TURB; rt_turb_default(&w[*nw].turb); w[*nw].turb.turbulence=tv; (*nw)++; }while(0)
#define SC(s) do{ xf_identity(xf); xf_scale(xf,v3(s,s,s)); *usexf=1; }while(0)
#define UN (void)xf;(void)usexf;(void)w;(void)nw
SETUP(s_bozo){UN; K(RT_PAT_BOZO); SC(0.5);}
SETUP(s_granite){UN; K(RT_PAT_GRANITE); SC(3);}
SETUP(s_marble){UN; K(RT_PAT_MARBLE); SC(2); TURB(v3(0.5,0.5,0.5));}
SETUP(s_marble0){UN; K(RT_PAT_MARBLE);}
SETUP(s_wood){UN; K(RT_PAT_WOOD); TURB(v3(0.1,0.1,0.1));}
SETUP(s_wood0){UN; K(RT_PAT_WOOD);}
SETUP(s_agate){UN; K(RT_PAT_AGATE);}
SETUP(s_agate2){UN; K(RT_PAT_AGATE); pp->pat.agate_turb=0.5; SC(2);}
SETUP(s_checker){UN; K(RT_PAT_CHECKER);}
SETUP(s_gradx){UN; K(RT_PAT_GRADIENT);}
SETUP(s_grad110){UN; K(RT_PAT_GRADIENT); pp->pat.gradient=v3(1,1,0);}
SETUP(s_spotted){UN; K(RT_PAT_SPOTTED);}
SETUP(s_bumps){UN; K(RT_PAT_BUMPS); SC(0.7);}
SETUP(s_ripples){UN; K(RT_PAT_RIPPLES);}
SETUP(s_ripples2){UN; K(RT_PAT_RIPPLES); pp->pat.frequency=2; pp->pat.phase=0.25;}
SETUP(s_waves){UN; K(RT_PAT_WAVES);}
SETUP(s_waves2){UN; K(RT_PAT_WAVES); pp->pat.frequency=2; pp->pat.phase=0.25;}
SETUP(s_wrinkles){UN; K(RT_PAT_WRINKLES);}
SETUP(s_dents){UN; K(RT_PAT_DENTS);}
SETUP(s_leopard){UN; K(RT_PAT_LEOPARD); SC(0.2);}
SETUP(s_onion){UN; K(RT_PAT_ONION);}
SETUP(s_radial){UN; K(RT_PAT_RADIAL);}
SETUP(s_hexagon){UN; K(RT_PAT_HEXAGON); pp->cmap.n=3;}
SETUP(s_brick){UN; K(RT_PAT_BRICK); SC(0.25);}
SETUP(s_crackle){UN; K(RT_PAT_CRACKLE);}
SETUP(s_crackle_f){UN; K(RT_PAT_CRACKLE); pp->pat.crackle_form=v3(1,0,0); pp->pat.crackle_metric=1; pp->pat.crackle_offset=0.2;}
SETUP(s_crackle_m3){UN; K(RT_PAT_CRACKLE); pp->pat.crackle_metric=3;}
SETUP(s_crackle_s){UN; K(RT_PAT_CRACKLE); pp->pat.crackle_solid=1;}
SETUP(s_cells){UN; K(RT_PAT_CELLS);}
SETUP(s_boxed){UN; K(RT_PAT_BOXED); SC(4);}
SETUP(s_spherical){UN; K(RT_PAT_SPHERICAL); SC(4);}
SETUP(s_cylindrical){UN; K(RT_PAT_CYLINDRICAL); SC(4);}
SETUP(s_planar){UN; K(RT_PAT_PLANAR); SC(4);}
SETUP(s_quilted){UN; K(RT_PAT_QUILTED);}
SETUP(s_quilted2){UN; K(RT_PAT_QUILTED); pp->pat.control0=0.2; pp->pat.control1=0.8;}
SETUP(s_spiral1){UN; K(RT_PAT_SPIRAL1); pp->pat.arms=3;}
SETUP(s_spiral2){UN; K(RT_PAT_SPIRAL2); pp->pat.arms=3;}
SETUP(s_mandel){UN; K(RT_PAT_MANDEL); pp->pat.max_iter=50; SC(1.5);}
SETUP(s_mandel3){UN; K(RT_PAT_MANDEL); pp->pat.max_iter=50; pp->pat.fractal_exponent=3; SC(1.5);}
SETUP(s_mandel5){UN; K(RT_PAT_MANDEL); pp->pat.max_iter=30; pp->pat.fractal_exponent=5; SC(1.5);}
SETUP(s_julia){UN; K(RT_PAT_JULIA); pp->pat.max_iter=30; pp->pat.julia_u=0.353; pp->pat.julia_v=0.288; SC(1.5);}
SETUP(s_magnet){UN; K(RT_PAT_MAGNET); pp->pat.max_iter=30; SC(1.5);}
SETUP(s_magnet2j){UN; K(RT_PAT_MAGNET); pp->pat.max_iter=30; pp->pat.fractal_exponent=2; pp->pat.magnet_julia=1; pp->pat.julia_u=0.3; pp->pat.julia_v=0.2; SC(1.5);}
SETUP(s_sine){UN; K(RT_PAT_GRADIENT); pp->pat.wave=RT_WAVE_SINE; pp->pat.frequency=2; pp->pat.phase=0.3;}
SETUP(s_tri){UN; K(RT_PAT_GRADIENT); pp->pat.wave=RT_WAVE_TRIANGLE; pp->pat.frequency=-1.5;}
SETUP(s_scallop){UN; K(RT_PAT_GRADIENT); pp->pat.wave=RT_WAVE_SCALLOP;}
SETUP(s_cubicw){UN; K(RT_PAT_BOZO); pp->pat.wave=RT_WAVE_CUBIC; pp->pat.frequency=3;}
SETUP(s_poly){UN; K(RT_PAT_GRADIENT); pp->pat.wave=RT_WAVE_POLY; pp->pat.exponent=3;}
SETUP(s_wturb){UN; K(RT_PAT_GRADIENT); w[0].kind=RT_WARP_EXTRA_TURB; rt_turb_default(&w[0].turb); w[0].turb.turbulence=v3(0.6,0.3,0.2); w[0].turb.octaves=4; w[0].turb.omega=0.6; w[0].turb.lambda=2.5; *nw=1;}
SETUP(s_bozoturb){UN; K(RT_PAT_BOZO); TURB(v3(1,1,1));}
SETUP(s_repeat){UN; K(RT_PAT_BOZO); w[0].kind=RT_WARP_REPEAT; w[0].repeat.axis=0; w[0].repeat.width=1.5; w[0].repeat.offset=v3(0,0.5,0.2); w[0].repeat.flip=v3(-1,1,1); *nw=1;}
SETUP(s_bh){UN; K(RT_PAT_CHECKER); SC(0.5); w[0].kind=RT_WARP_BLACK_HOLE; w[0].bh.center=v3(0.5,0.3,0); w[0].bh.radius=2.5; w[0].bh.strength=1; w[0].bh.power=2; *nw=1;}
SETUP(s_bhrep){UN; K(RT_PAT_CHECKER); SC(0.5); w[0].kind=RT_WARP_BLACK_HOLE; w[0].bh.center=v3(0.,0.,0); w[0].bh.radius=1.2; w[0].bh.strength=1.5; w[0].bh.power=1.5; w[0].bh.repeat=1; w[0].bh.repeat_vec=v3(3,3,0); w[0].bh.inverse=1; *nw=1; rt_warp_black_hole_fixup(&w[0]);}
SETUP(s_square){UN; K(RT_PAT_SQUARE); pp->cmap.n=4;}
SETUP(s_cubicp){UN; K(RT_PAT_CUBIC); pp->cmap.n=6;}
SETUP(s_triang){UN; K(RT_PAT_TRIANGULAR); pp->cmap.n=6;}
SETUP(s_gran1){UN; K(RT_PAT_GRANITE); pp->pat.noise_generator=1; SC(3);}
SETUP(s_wrink3){UN; K(RT_PAT_WRINKLES); pp->pat.noise_generator=3;}
SETUP(s_marble3){UN; K(RT_PAT_MARBLE); pp->pat.noise_generator=3; TURB(v3(0.7,0.7,0.7));}
#define MW(kd) do{ rt_warp_init(&w[*nw],kd); (*nw)++; }while(0)
SETUP(s_wplanar){UN; K(RT_PAT_BOZO); MW(RT_WARP_PLANAR); w[0].map.offset=0.3;}
SETUP(s_wplanar_y){UN; K(RT_PAT_BOZO); MW(RT_WARP_PLANAR); w[0].map.orientation=v3(0,1,0);}
SETUP(s_wcyl){UN; K(RT_PAT_CHECKER); MW(RT_WARP_CYLINDRICAL); SC(0.25);}
SETUP(s_wcyl_o){UN; K(RT_PAT_CHECKER); MW(RT_WARP_CYLINDRICAL); w[0].map.orientation=v3_norm(v3(1,1,0)); w[0].map.dist_exp=1; SC(0.25);}
SETUP(s_wsph){UN; K(RT_PAT_CHECKER); MW(RT_WARP_SPHERICAL); w[0].map.orientation=v3(0,1,0); w[0].map.dist_exp=1; SC(0.25);}
SETUP(s_wtor){UN; K(RT_PAT_CHECKER); MW(RT_WARP_TOROIDAL); w[0].map.major_radius=2; w[0].map.dist_exp=0.5; SC(0.25);}
SETUP(s_wcub){UN; K(RT_PAT_CHECKER); MW(RT_WARP_CUBIC); SC(0.1);}
SETUP(s_far){UN; K(RT_PAT_BOZO); xf_identity(xf); xf_translate(xf,v3(-12345.5,20000.25,-30000)); *usexf=1;}
SETUP(s_marbleoct){UN; K(RT_PAT_MARBLE); w[0].kind=RT_WARP_TURB; rt_turb_default(&w[0].turb); w[0].turb.turbulence=v3(1,0.5,0.2); w[0].turb.octaves=3; w[0].turb.omega=0.7; w[0].turb.lambda=3; *nw=1;}
SETUP(s_woodrot){UN; K(RT_PAT_WOOD); TURB(v3(0.05,0.05,0.05)); Xform a,b; xf_scale(&a,v3(0.5,0.5,0.5)); xf_rotate(&b,v3(30,40,0)); xf_compose(xf,&a,&b); *usexf=1;}
static RtPigmentPattern subpp[3]; static RgPigment subpig[3]; static const RgPigment *subs[3]; static double subv[3]; static Xform subxf[3];
static void mk_sub(int i, RtPatKind k, double sc){ memset(&subpp[i],0,sizeof subpp[i]); rt_pattern_init(&subpp[i].pat,k); subpp[i].cmap.n=2; subpp[i].cmap.e=gray; memset(&subpig[i],0,sizeof subpig[i]); subpig[i].kind=RG_PIG_PATTERN; subpig[i].pattern=&subpp[i]; if(sc!=1){ xf_scale(&subxf[i],v3(sc,sc,sc)); subpig[i].xf=&subxf[i]; } subs[i]=&subpig[i]; }
SETUP(s_pmap){UN; K(RT_PAT_GRADIENT); memset(&subpig[0],0,sizeof subpig[0]); subpig[0].kind=RG_PIG_SOLID; subpig[0].color.r=subpig[0].color.g=subpig[0].color.b=0.1; subs[0]=&subpig[0]; mk_sub(1,RT_PAT_BOZO,1); subv[0]=0.2; subv[1]=0.8; pp->nsub=2; pp->sub=subs; pp->sub_value=subv;}
SETUP(s_avg){UN; K(RT_PAT_AVERAGE); mk_sub(0,RT_PAT_GRADIENT,2); mk_sub(1,RT_PAT_BOZO,2); subv[0]=1; subv[1]=3; pp->nsub=2; pp->sub=subs; pp->sub_value=subv; SC(2);}
SETUP(s_pmapsc){UN; K(RT_PAT_GRADIENT); mk_sub(0,RT_PAT_ONION,2); mk_sub(1,RT_PAT_BOZO,2); subv[0]=0.2; subv[1]=0.8; pp->nsub=2; pp->sub=subs; pp->sub_value=subv; SC(2);}
static RtPigmentPattern ppsub; static RgPigment ppig; static RtBlendEntry ppent[2]={{0,{0,0,0,0,0}},{1,{1,0.5,0.2,0,0}}};
static double ppcb(void *c, V3 p){ (void)c; return rt_color_grey(rt_pigment_color(&ppig,p)); }
SETUP(s_ppat){UN; K(RT_PAT_CALLBACK); memset(&ppsub,0,sizeof ppsub); rt_pattern_init(&ppsub.pat,RT_PAT_GRADIENT); ppsub.cmap.n=2; ppsub.cmap.e=ppent; memset(&ppig,0,sizeof ppig); ppig.kind=RG_PIG_PATTERN; ppig.pattern=&ppsub; pp->pat.cb=ppcb; pp->pat.cb_raw=1;}
static double in_sphere(void *c, V3 p){ (void)c; V3 d=v3_sub(p,v3(1,-2,0)); return v3_dot(d,d) < 4.0 ? 1.0 : 0.0; }
SETUP(s_object){UN; K(RT_PAT_OBJECT); pp->pat.cb=in_sphere; pp->cmap.n=2; }
SETUP(s_object_d){UN; K(RT_PAT_OBJECT); pp->pat.cb=in_sphere; }
#define CM " color_map { [0 rgb 0] [1 rgb 1] }"
static Case cases[]={
 {"bozo_default",'z',8,1.5,-2.5,"bozo scale 0.5", s_bozo},
 {"wood_default",'z',8,1.5,-2.5,"wood turbulence 0.1", s_wood},
 {"marble_default",'z',8,1.5,-2.5,"marble turbulence 0.5 scale 2", s_marble},
 {"agate_default",'z',8,1.5,-2.5,"agate", s_agate},
 {"checker_default",'z',8,1.5,-2.5,"checker", s_checker},
 {"hexagon_default",'y',8,1.5,-2.5,"hexagon", s_hexagon},
 {"brick_default",'z',8,1.5,-2.5,"brick scale 0.25", s_brick},
 {"radial_default",'y',8,1.5,-2.5,"radial", s_radial},
 {"mandel_default",'z',8,1.5,-2.5,"mandel 50 scale 1.5", s_mandel},
 {"cubic_default",'z',8,0.5,0.3,"cubic", s_cubicp},
 {"square_default",'y',8,1.5,-2.5,"square", s_square},
 {"triangular_default",'y',8,1.5,-2.5,"triangular", s_triang},
 {"granite_default",'z',8,1.5,-2.5,"granite scale 3", s_granite},
 {"warp_planar",'z',8,1.5,-2.5,"bozo warp { planar z, 0.3 }" CM, s_wplanar},
 {"warp_planar_y",'z',8,1.5,-2.5,"bozo warp { planar y, 0 }" CM, s_wplanar_y},
 {"warp_cylindrical",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1 warp { cylindrical } scale 0.25", s_wcyl},
 {"warp_cylindrical_o",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1 warp { cylindrical orientation <1,1,0> dist_exp 1 } scale 0.25", s_wcyl_o},
 {"warp_spherical",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1 warp { spherical orientation y dist_exp 1 } scale 0.25", s_wsph},
 {"warp_toroidal",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1 warp { toroidal major_radius 2 dist_exp 0.5 } scale 0.25", s_wtor},
 {"warp_cubic",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1 warp { cubic } scale 0.1", s_wcub},
 {"bozo_far_translate",'z',8,1.5,-2.5,"bozo translate <-12345.5,20000.25,-30000>" CM, s_far},
 {"marble_octaves",'z',8,1.5,-2.5,"marble turbulence <1,0.5,0.2> octaves 3 omega 0.7 lambda 3" CM, s_marbleoct},
 {"wood_scale_rotate",'z',8,1.5,-2.5,"wood turbulence 0.05 scale 0.5 rotate <30,40,0>" CM, s_woodrot},
 {"pigment_map",'z',8,1.5,-2.5,"gradient x pigment_map { [0.2 color rgb 0.1] [0.8 bozo color_map { [0 rgb 0] [1 rgb 1] }] }", s_pmap},
 {"pigment_map_scaled",'z',8,1.5,-2.5,"gradient x pigment_map { [0.2 onion color_map { [0 rgb 0] [1 rgb 1] }] [0.8 bozo color_map { [0 rgb 0] [1 rgb 1] }] } scale 2", s_pmapsc},
 {"average",'z',8,1.5,-2.5,"average pigment_map { [1 gradient x color_map { [0 rgb 0] [1 rgb 1] }] [3 bozo color_map { [0 rgb 0] [1 rgb 1] }] } scale 2", s_avg},
 {"pigment_pattern",'z',8,1.5,-2.5,"pigment_pattern { gradient x color_map { [0 rgb 0] [1 rgb <1,0.5,0.2>] } }" CM, s_ppat},
 {"object",'z',8,1.5,-2.5,"object { sphere { <1,-2,0>, 2 } color rgb 0 color rgb 1 }", s_object},
 {"object_default",'z',8,1.5,-2.5,"object { sphere { <1,-2,0>, 2 } }", s_object_d},
 {"bozo",'z',8,1.5,-2.5,"bozo scale 0.5" CM, s_bozo},
 {"granite",'z',8,1.5,-2.5,"granite scale 3" CM, s_granite},
 {"marble",'z',8,1.5,-2.5,"marble turbulence 0.5 scale 2" CM, s_marble},
 {"marble_noturb",'z',8,1.5,-2.5,"marble" CM, s_marble0},
 {"wood",'z',8,1.5,-2.5,"wood turbulence 0.1" CM, s_wood},
 {"wood_noturb",'z',8,1.5,-2.5,"wood" CM, s_wood0},
 {"agate",'z',8,1.5,-2.5,"agate" CM, s_agate},
 {"agate_turb0.5",'z',8,1.5,-2.5,"agate agate_turb 0.5 scale 2" CM, s_agate2},
 {"checker",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1", s_checker},
 {"gradient_x",'z',8,1.5,-2.5,"gradient x" CM, s_gradx},
 {"gradient_110",'z',8,1.5,-2.5,"gradient <1,1,0>" CM, s_grad110},
 {"spotted",'z',8,1.5,-2.5,"spotted" CM, s_spotted},
 {"bumps",'z',8,1.5,-2.5,"bumps scale 0.7" CM, s_bumps},
 {"ripples",'z',8,1.5,-2.5,"ripples" CM, s_ripples},
 {"ripples_f2",'z',8,1.5,-2.5,"ripples frequency 2 phase 0.25" CM, s_ripples2},
 {"waves",'z',8,1.5,-2.5,"waves" CM, s_waves},
 {"waves_f2",'z',8,1.5,-2.5,"waves frequency 2 phase 0.25" CM, s_waves2},
 {"wrinkles",'z',8,1.5,-2.5,"wrinkles" CM, s_wrinkles},
 {"dents",'z',8,1.5,-2.5,"dents" CM, s_dents},
 {"leopard",'z',8,1.5,-2.5,"leopard scale 0.2" CM, s_leopard},
 {"onion",'z',8,1.5,-2.5,"onion" CM, s_onion},
 {"radial",'y',8,1.5,-2.5,"radial" CM, s_radial},
 {"hexagon",'y',8,1.5,-2.5,"hexagon color rgb 0 color rgb 0.5 color rgb 1", s_hexagon},
 {"brick",'z',8,1.5,-2.5,"brick color rgb 0 color rgb 1 scale 0.25", s_brick},
 {"crackle",'z',8,1.5,-2.5,"crackle" CM, s_crackle},
 {"crackle_form_metric1_offset",'z',8,1.5,-2.5,"crackle form <1,0,0> metric 1 offset 0.2" CM, s_crackle_f},
 {"crackle_metric3",'z',8,1.5,-2.5,"crackle metric 3" CM, s_crackle_m3},
 {"crackle_solid",'z',8,1.5,-2.5,"crackle solid" CM, s_crackle_s},
 {"cells",'z',8,1.5,-2.5,"cells" CM, s_cells},
 {"boxed",'z',8,1.5,-2.5,"boxed scale 4" CM, s_boxed},
 {"spherical",'z',8,1.5,-2.5,"spherical scale 4" CM, s_spherical},
 {"cylindrical",'z',8,1.5,-2.5,"cylindrical scale 4" CM, s_cylindrical},
 {"planar",'z',8,1.5,-2.5,"planar scale 4" CM, s_planar},
 {"quilted",'z',8,1.5,-2.5,"quilted" CM, s_quilted},
 {"quilted_c",'z',8,1.5,-2.5,"quilted control0 0.2 control1 0.8" CM, s_quilted2},
 {"spiral1",'z',8,1.5,-2.5,"spiral1 3" CM, s_spiral1},
 {"spiral2",'z',8,1.5,-2.5,"spiral2 3" CM, s_spiral2},
 {"mandel",'z',8,1.5,-2.5,"mandel 50 scale 1.5" CM, s_mandel},
 {"mandel3",'z',8,1.5,-2.5,"mandel 50 exponent 3 scale 1.5" CM, s_mandel3},
 {"mandel5",'z',8,1.5,-2.5,"mandel 30 exponent 5 scale 1.5" CM, s_mandel5},
 {"julia",'z',8,1.5,-2.5,"julia <0.353,0.288>, 30 scale 1.5" CM, s_julia},
 {"magnet1m",'z',8,1.5,-2.5,"magnet 1 mandel 30 scale 1.5" CM, s_magnet},
 {"magnet2j",'z',8,1.5,-2.5,"magnet 2 julia <0.3,0.2>, 30 scale 1.5" CM, s_magnet2j},
 {"sine_wave",'z',8,1.5,-2.5,"gradient x sine_wave frequency 2 phase 0.3" CM, s_sine},
 {"triangle_wave",'z',8,1.5,-2.5,"gradient x triangle_wave frequency -1.5" CM, s_tri},
 {"scallop_wave",'z',8,1.5,-2.5,"gradient x scallop_wave" CM, s_scallop},
 {"cubic_wave",'z',8,1.5,-2.5,"bozo cubic_wave frequency 3" CM, s_cubicw},
 {"poly_wave",'z',8,1.5,-2.5,"gradient x poly_wave 3" CM, s_poly},
 {"warp_turbulence",'z',8,1.5,-2.5,"gradient x warp { turbulence <0.6,0.3,0.2> octaves 4 omega 0.6 lambda 2.5 }" CM, s_wturb},
 {"bozo_turbulence",'z',8,1.5,-2.5,"bozo turbulence 1" CM, s_bozoturb},
 {"warp_repeat",'z',8,1.5,-2.5,"bozo warp { repeat x*1.5 offset <0,0.5,0.2> flip x }" CM, s_repeat},
 {"black_hole",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1 warp { black_hole <0.5,0.3,0>, 2.5 } scale 0.5", s_bh},
 {"black_hole_rep_inv",'z',8,1.5,-2.5,"checker color rgb 0 color rgb 1 warp { black_hole <0,0,0>, 1.2 strength 1.5 falloff 1.5 repeat <3,3,0> inverse } scale 0.5", s_bhrep},
 {"square",'y',8,1.5,-2.5,"square color rgb 0 color rgb 0.33 color rgb 0.66 color rgb 1", s_square},
 {"cubic",'z',8,0.5,0.3,"cubic color rgb 0 color rgb 0.2 color rgb 0.4 color rgb 0.6 color rgb 0.8 color rgb 1", s_cubicp},
 {"triangular",'y',8,1.5,-2.5,"triangular color rgb 0 color rgb 0.2 color rgb 0.4 color rgb 0.6 color rgb 0.8 color rgb 1", s_triang},
 {"granite_gen1",'z',8,1.5,-2.5,"granite noise_generator 1 scale 3" CM, s_gran1},
 {"wrinkles_gen3",'z',8,1.5,-2.5,"wrinkles noise_generator 3" CM, s_wrink3},
 {"marble_gen3",'z',8,1.5,-2.5,"marble noise_generator 3 turbulence 0.7" CM, s_marble3},
};
static void run_sphere(const char*name,const char*sdl, RtPattern *pat){
  FILE*f=fopen("s.pov","w");
  fprintf(f,"global_settings { assumed_gamma 1.0 }\ncamera { orthographic location <0,0,-10> direction z up y*8 right x*8 }\nsphere { 0, 3.5 pigment { %s color_map { [0 rgb 0] [1 rgb 1] } } finish { ambient 1 diffuse 0 } }\n",sdl); fclose(f);
  if(system("povray +Is.pov +Os.png +W128 +H128 -D -V -A >/dev/null 2>s.err && oiiotool s.png -o s.ppm")){printf("%s POV FAILED\n",name);return;}
  f=fopen("s.ppm","rb"); int w,h,m; if(fscanf(f,"P6 %d %d %d",&w,&h,&m)!=3)return; fgetc(f); unsigned char*px=malloc(w*h*3); if(fread(px,1,w*h*3,f)){} fclose(f);
  RtPigmentPattern pp; memset(&pp,0,sizeof pp); pp.pat=*pat; pp.cmap.n=2; pp.cmap.e=gray; RgPigment pig; memset(&pig,0,sizeof pig); pig.kind=RG_PIG_PATTERN; pig.pattern=&pp;
  int maxd=0; long nd=0,n=0;
  for(int j=0;j<h;j++)for(int i=0;i<w;i++){ double x=-4+(i+.5)*8/w, y=4-(j+.5)*8/h; double r2=3.5*3.5-x*x-y*y; if(r2<0.05) continue; V3 P=v3(x,y,-sqrt(r2)); RtPatCtx c={1,v3_scale(P,1/3.5),P,1,v3(0,0,1)};
    RgColor col=rt_pigment_color_ctx(&pig,P,&c); int d=abs(enc(col.r)-px[3*(j*w+i)]); if(d>maxd)maxd=d; if(d>1)nd++; n++; }
  printf("%-28s max byte diff %3d  pixels off>1: %5ld/%ld\n",name,maxd,nd,n);
}

static void slope_cases(void){ RtPattern p;
 rt_pattern_init(&p,RT_PAT_SLOPE); rt_pattern_slope_setup(&p,v3(0,1,0),0,0,v3(0,0,0),0,0,0); run_sphere("slope_y","slope y",&p);
 rt_pattern_init(&p,RT_PAT_SLOPE); rt_pattern_slope_setup(&p,v3(1,1,0),0.3,0.7,v3(0,0,0),0,0,0); run_sphere("slope_range","slope { <1,1,0>, 0.3, 0.7 }",&p);
 rt_pattern_init(&p,RT_PAT_SLOPE); rt_pattern_slope_setup(&p,v3(0,1,0),0,0,v3(0,2,0),-3,3,0); run_sphere("slope_altitude","slope { y altitude <0,2,0>, -3, 3 }",&p);
 rt_pattern_init(&p,RT_PAT_SLOPE); rt_pattern_slope_setup(&p,v3(2,5,-6),0,0,v3(0,0,0),0,0,1); run_sphere("slope_point_at","slope { point_at <2,5,-6> }",&p);
 rt_pattern_init(&p,RT_PAT_AOI); run_sphere("aoi","aoi",&p);
}

/* ---- normals: a lit plane, colour = N.L of prt's perturbed normal ------------------------ */
typedef struct NCase { const char *name; const char *sdl; void (*setup)(RtNormalPattern*, RgNormal*, Xform*); int sphere; } NCase;
#define NSETUP(nm) static void nm(RtNormalPattern *np, RgNormal *nr, Xform *xf)
#define NK(k, amt) do{ rt_normal_pattern_init(np,k); nr->amount=amt; (void)xf; }while(0)
#define NSC(s) do{ xf_scale(xf,v3(s,s,s)); nr->xf=xf; }while(0)
static RtWarp nwarp[2];
static RtNormalPattern subn[2]; static RgNormal subnr[2]; static const RgNormal *subnp[2]; static double subnv[2];
static RtSlopeEntry smap[3]={{0,0,1},{0.5,1,-1},{1,0,-1}};
NSETUP(n_bumps){NK(RT_PAT_BUMPS,0.5); NSC(0.5);}
NSETUP(n_dents){NK(RT_PAT_DENTS,1.0);}
NSETUP(n_ripples){NK(RT_PAT_RIPPLES,0.8);}
NSETUP(n_waves){NK(RT_PAT_WAVES,0.8); np->pat.frequency=2;}
NSETUP(n_wrinkles){NK(RT_PAT_WRINKLES,0.7);}
NSETUP(n_quilted){NK(RT_PAT_QUILTED,1.0); NSC(0.5);}
NSETUP(n_granite){NK(RT_PAT_GRANITE,0.6); NSC(2);}
NSETUP(n_marble){NK(RT_PAT_MARBLE,0.5); nwarp[0].kind=RT_WARP_TURB; rt_turb_default(&nwarp[0].turb); nwarp[0].turb.turbulence=v3(0.5,0.5,0.5); np->pat.warps=nwarp; np->pat.nwarps=1;}
NSETUP(n_grad_slope){NK(RT_PAT_GRADIENT,1.0); np->nslope=3; np->slope_map=smap;}
NSETUP(n_checker){NK(RT_PAT_CHECKER,0.5); }
NSETUP(n_bozo_acc){NK(RT_PAT_BOZO,1.0); np->delta=0.05;}
NSETUP(n_facets){NK(RT_PAT_FACETS,0.5); np->facets_coords=0.5; np->facets_size=0.5;}
NSETUP(n_crackle){NK(RT_PAT_CRACKLE,0.8);}
NSETUP(n_facets_s){NK(RT_PAT_FACETS,0.5);}
static void mk_subn(int i, RtPatKind k, double amt){ rt_normal_pattern_init(&subn[i],k); memset(&subnr[i],0,sizeof subnr[i]); subnr[i].amount=amt; subnr[i].pattern=&subn[i]; subnp[i]=&subnr[i]; }
NSETUP(n_nmap){NK(RT_PAT_GRADIENT,0.5); mk_subn(0,RT_PAT_BUMPS,0.6); mk_subn(1,RT_PAT_WRINKLES,0.6); subnv[0]=0.3; subnv[1]=0.7; np->nsub=2; np->sub=subnp; np->sub_value=subnv;}
NSETUP(n_avg){NK(RT_PAT_AVERAGE,0.5); mk_subn(0,RT_PAT_BUMPS,0.6); mk_subn(1,RT_PAT_RIPPLES,0.9); subnv[0]=1; subnv[1]=2; np->nsub=2; np->sub=subnp; np->sub_value=subnv;}
static NCase ncases[]={
 {"n_bumps","bumps 0.5 scale 0.5",n_bumps,0},
 {"n_dents","dents 1",n_dents,0},
 {"n_ripples","ripples 0.8",n_ripples,0},
 {"n_waves","waves 0.8 frequency 2",n_waves,0},
 {"n_wrinkles","wrinkles 0.7",n_wrinkles,0},
 {"n_quilted","quilted 1 scale 0.5",n_quilted,0},
 {"n_granite","granite 0.6 scale 2",n_granite,0},
 {"n_marble","marble 0.5 turbulence 0.5",n_marble,0},
 {"n_gradient_slope_map","gradient x 1 slope_map { [0 <0,1>] [0.5 <1,-1>] [1 <0,-1>] }",n_grad_slope,0},
 {"n_checker","checker 0.5",n_checker,0},
 {"n_bozo_accuracy","bozo 1 accuracy 0.05",n_bozo_acc,0},
 {"n_facets_coords","facets coords 0.5 size 0.5",n_facets,0},
 {"n_crackle","crackle 0.8",n_crackle,0},
 {"n_normal_map","gradient x normal_map { [0.3 bumps 0.6] [0.7 wrinkles 0.6] }",n_nmap,0},
 {"n_average","average normal_map { [1 bumps 0.6] [2 ripples 0.9] }",n_avg,0},
 {"n_sphere_facets","facets size 0.1",n_facets_s,1},
 {"n_sphere_bumps","bumps 0.5 scale 0.5",n_bumps,1},
 {"n_sphere_granite","granite 0.6 scale 2",n_granite,1},
};
static void normal_cases(const char *filter){
  int N=128; double S=8, cx=1.5, cy=-2.5; V3 L=v3_norm(v3(-1,1,-1));
  for(size_t c=0;c<sizeof ncases/sizeof *ncases;c++){
    NCase *k=&ncases[c];
    if(filter && !strstr(k->name,filter)) continue;
    FILE*f=fopen("n.pov","w");
    fprintf(f,"#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { orthographic location <%g,%g,-10> direction z up y*%g right x*%g }\n",cx,cy,S,S);
    fprintf(f,"light_source { <-100,100,-100> color rgb 1 parallel point_at <0,0,0> shadowless }\n");
    if(k->sphere) fprintf(f,"sphere { <%g,%g,0>, 3.5 pigment { rgb 1 } normal { %s } finish { ambient 0 diffuse 1 } }\n",cx,cy,k->sdl);
    else fprintf(f,"plane { z, 0.37 pigment { rgb 1 } normal { %s } finish { ambient 0 diffuse 1 } }\n",k->sdl);
    fclose(f);
    remove("n.png"); remove("n.ppm");
    char buf[512]; snprintf(buf,sizeof buf,"povray +In.pov +On.png +W%d +H%d -D -V -A >/dev/null 2>n.err && oiiotool n.png -o n.ppm",N,N);
    if(system(buf)){ printf("%-28s POV FAILED\n",k->name); continue; }
    f=fopen("n.ppm","rb"); int w,h,mx; if(fscanf(f,"P6 %d %d %d",&w,&h,&mx)!=3) return; fgetc(f);
    unsigned char*px=malloc(w*h*3); if(fread(px,1,w*h*3,f)){} fclose(f);
    RtNormalPattern np; RgNormal nr; Xform xf; memset(&nr,0,sizeof nr); memset(nwarp,0,sizeof nwarp);
    k->setup(&np,&nr,&xf); nr.pattern=&np;
    int maxd=0; long nd=0;
    for(int j=0;j<h;j++)for(int i=0;i<w;i++){
      V3 P=v3(cx-S/2+(i+0.5)*S/w, cy+S/2-(j+0.5)*S/h, 0.37), N0=v3(0,0,-1);
      if(k->sphere){ double a=P.x-cx, b=P.y-cy, r2=3.5*3.5-a*a-b*b; if(r2<0.05) continue; P.z=-sqrt(r2); N0=v3_norm(v3(a,b,P.z)); }
      RtPatCtx ctx={1,N0,P,1,v3(0,0,1)};
      V3 n=rt_normal_perturb(&nr,P,N0,&ctx);
      double v=v3_dot(n,L); if(v<0) v=0;
      int d=abs(enc(v)-px[3*(j*w+i)]); if(d>maxd)maxd=d; if(d>1)nd++;
    }
    printf("%-28s max byte diff %3d  pixels off>1: %5ld/%d (%.2f%%)\n",k->name,maxd,nd,w*h,100.0*nd/(w*h));
    fflush(stdout); free(px);
  }
}

int main(int argc, char **argv){
  if(argc>1 && !strcmp(argv[1],"--slope")){ slope_cases(); return 0; }
  if(argc>1 && !strcmp(argv[1],"--normal")){ normal_cases(argc>2?argv[2]:NULL); return 0; }
  int N=128;
  for(size_t c=0;c<sizeof cases/sizeof *cases;c++){
    Case *k=&cases[c];
    if(argc>1 && !strstr(k->name,argv[1])) continue;
    char buf[4096];
    FILE*f=fopen("o.pov","w");
    fprintf(f,"global_settings { assumed_gamma 1.0 }\n");
    if(k->plane=='z') fprintf(f,"camera { orthographic location <%g,%g,-10> direction z up y*%g right x*%g }\nplane { z, 0.37 ",k->cx,k->cy,k->S,k->S);
    else fprintf(f,"camera { orthographic location <%g,10,%g> direction -y up z*%g right x*%g }\nplane { y, 0.37 ",k->cx,k->cy,k->S,k->S);
    fprintf(f,"pigment { %s } finish { ambient 1 diffuse 0 } }\n", k->sdl); fclose(f);
    remove("o.png"); remove("o.ppm");
    snprintf(buf,sizeof buf,"povray +Io.pov +Oo.png +W%d +H%d -D -V -A >/dev/null 2>o.err && oiiotool o.png -o o.ppm",N,N);
    if(system(buf)){ printf("%-28s POV FAILED\n",k->name); continue; }
    f=fopen("o.ppm","rb"); int w,h,mx; if(fscanf(f,"P6 %d %d %d",&w,&h,&mx)!=3) return 1; fgetc(f);
    unsigned char*px=malloc(w*h*3); if(fread(px,1,w*h*3,f)){} fclose(f);
    RtPigmentPattern pp; memset(&pp,0,sizeof pp); Xform xf; int usexf=0; RtWarp wl[4]; memset(wl,0,sizeof wl); int nw=0;
    k->setup(&pp,&xf,&usexf,wl,&nw);
    pp.pat.warps=wl; pp.pat.nwarps=nw;
    RtBlendEntry ents[6];
    int dflt = strstr(k->name,"default")!=NULL;
    if(dflt || pp.nsub){ pp.cmap.n=0; }
    else if(pp.cmap.n>0){ /* discrete list of greys */
      static const double g2[2]={0,1}, g3[3]={0,0.5,1}, g4[4]={0,0.33,0.66,1}, g6[6]={0,0.2,0.4,0.6,0.8,1};
      const double*g=pp.cmap.n==2?g2:pp.cmap.n==3?g3:pp.cmap.n==4?g4:g6;
      for(int i=0;i<pp.cmap.n;i++){ RgColor cc={g[i],g[i],g[i],0,0}; ents[i].value=i; ents[i].color=cc; }
      pp.cmap.e=ents;
    } else { pp.cmap.n=2; pp.cmap.e=gray; }
    RgPigment pig; memset(&pig,0,sizeof pig); pig.kind=RG_PIG_PATTERN; pig.xf=usexf?&xf:NULL; pig.pattern=&pp;
    int maxd=0; long nd=0; double maxv=0;
    for(int j=0;j<h;j++)for(int i=0;i<w;i++){
      double a=-k->S/2+(i+0.5)*k->S/w, b=k->S/2-(j+0.5)*k->S/h;
      V3 P = k->plane=='z'? v3(k->cx+a,k->cy+b,0.37) : v3(k->cx+a,0.37,k->cy+b);
      RgColor col=rt_pigment_pattern_color(&pig,P);
      int d=abs(enc(col.r)-px[3*(j*w+i)]); int d2=abs(enc(col.g)-px[3*(j*w+i)+1]); int d3=abs(enc(col.b)-px[3*(j*w+i)+2]); if(d2>d)d=d2; if(d3>d)d=d3; if(d>maxd)maxd=d; if(d>1)nd++;
      double pv = px[3*(j*w+i)]/255.0; pv = pv<=0.04045? pv/12.92 : pow((pv+0.055)/1.055,2.4);
      double cv = col.r<0?0:col.r>1?1:col.r; if(fabs(pv-cv)>maxv) maxv=fabs(pv-cv);
    }
    printf("%-28s max byte diff %3d  pixels off>1: %5ld/%d (%.2f%%)  max linear err %.4f\n",k->name,maxd,nd,w*h,100.0*nd/(w*h),maxv);
    fflush(stdout); free(px);
  }
}
