% writing JSON into a folder that does not exist (inside the -o folder) is an ioerror
% args: -o /tmp/gmlrun_golden_io_missing
<< /a 1 >> outdir "/nonexistent_gmlrun_dir/r.json" concat writejson
% expect error: ioerror in 'writejson'
