% a camera's /inset draws a close-up into the picture's corner; one as large as the picture, or
% not [parts camera size], is refused
% args: -o /tmp/gmlrun_golden_render_inset -I {here}/../geometry
"../geometry/cube.inc" run
unitcube << /up (0,0,1) /inset [ unitcube << /eye (0.5,-3,0.5) /target (0.5,0.5,0.5) >> [ 30 20 ] ] >> [ 64 48 ]
  outdir "/inset.png" concat render
count =
{ unitcube << /inset [ unitcube << >> [ 60 40 ] ] >> [ 64 48 ] outdir "/big.png" concat render } stopped = $error /errorname get =
unitcube << /inset [ unitcube null ] >> [ 64 48 ] outdir "/bad.png" concat render
% expect: 0
% expect: true
% expect: rangecheck
% expect error: typecheck in 'render'
% expect stderr: /inset must be [parts camera [w h]]
