% an uncaught error inside a file that is run is reported in that file, then the script
"helpers/stops.inc" run
% expect: in stops.inc
% expect error: undefined
% expect stderr: stops.inc:3:1: undefined
% expect stderr: run_error_traceback_names_file.gml:2
