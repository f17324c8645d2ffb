% an unknown extension is refused, naming the supported ones
% args: -o /tmp/gmlrun_golden_io_ext -I {here}/../geometry
"../geometry/cube.inc" run
unitcube outdir "/cube.xyz" concat savemesh
% expect error: ioerror in 'savemesh'
% expect stderr: unknown extension
