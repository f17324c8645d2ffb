% a single < is not GML (no hex strings): syntaxerror
<41>
% expect error: syntaxerror
