% the report gives the line and column of the bad token
/ok 1 def
  ok ok add
      "unterminated
% expect error: syntaxerror
% expect stderr: syntaxerror_position.gml:4:7: syntaxerror
