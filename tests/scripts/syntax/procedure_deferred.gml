% a procedure is pushed, not run, when read; nested braces nest
{1 2 add} type = {{{}}} == {} length =
% expect: arraytype
% expect: {{{}}}
% expect: 0
