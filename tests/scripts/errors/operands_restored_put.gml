% put with a bad value keeps string, index and value
{"abc" 0 300 put} stopped pstack
% expect: true
% expect: 300
% expect: 0
% expect: "abc"
