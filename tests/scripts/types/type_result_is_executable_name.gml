% type returns an executable name, so it can select a procedure from a dictionary
<< /integertype {"int"} /stringtype {"str"} >> begin
42 type exec = "x" type exec =
end
% expect: int
% expect: str
