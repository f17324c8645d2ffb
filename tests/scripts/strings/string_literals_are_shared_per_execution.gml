% a string literal inside a procedure is one object: a put into it persists across calls
/g {"xyz"} def g 0 65 put g =
% expect: Ayz
