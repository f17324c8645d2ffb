% writejson writes a dictionary; writing it again in the same place is fine
% args: -o /tmp/gmlrun_golden_io_json
<< /a 1 /b [1 2.5 "x"] /v (1,2,3) >> dup outdir "/r.json" concat writejson
outdir "/r.json" concat writejson "written" =
% expect: written
