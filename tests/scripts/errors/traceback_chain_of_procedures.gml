% after the error line come the procedures that were running, innermost first
/g {
  1 "x" add
  0 pop
} def
/f { g 0 pop } def
f
% expect error: typecheck in 'add'
% expect stderr: traceback_chain_of_procedures.gml:3:9: typecheck in 'add'
% expect stderr:   in 'g' at
% expect stderr: traceback_chain_of_procedures.gml:3:9
% expect stderr:   in 'f' at
% expect stderr: traceback_chain_of_procedures.gml:6:6
