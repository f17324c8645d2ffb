% an undefined name inside a procedure is reported where the name is written
/f {
  1 2
    missing
  3
} def
f
% expect error: undefined
% expect stderr: undefined_position_in_procedure.gml:4:5: undefined
