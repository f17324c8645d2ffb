% a { with no } is a syntaxerror reported at the {
"ok" =
1 {2 {3}
% expect: ok
% expect error: syntaxerror
% expect stderr: unterminated_procedure_syntaxerror.gml:3:3:
