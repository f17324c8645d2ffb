% writing JSON into a folder that does not exist is an ioerror
<< /a 1 >> "/nonexistent_gmlrun_dir/r.json" writejson
% expect error: ioerror in 'writejson'
