% every core error caught by stopped, with its name from $error
/try { stopped { $error /errorname get == } { "no error" = } ifelse clear } def
{ pop } try
{ 1 exch } try
{ add } try
{ 1 "a" add } try
{ 1 /x sub } try
{ "abc" 1 2 3 roll } try
{ [1 2] 1.5 get } try
{ true 1 and } try
{ 1 1.5 and } try
{ 1 2 lt 3 and } try
{ "a" 1 lt } try
{ 3 -1 roll } try
{ [1 2 3] 3 get } try
{ [1 2 3] -1 get } try
{ "abc" 5 get } try
{ [1 2 3] 2 2 getinterval } try
{ -1 array } try
{ -1 string } try
{ 1 2 3 -1 index } try
{ 1 2 5 index } try
{ 1 2 3 2 -1 copy } try
{ "abc" 0 300 put } try
{ 12345 3 string cvs } try
{ nosuchname } try
{ /nosuchname load } try
{ 5 dict /k get } try
{ 1 0 div } try
{ 1.5 0 div } try
{ 1 0 idiv } try
{ 1 0 mod } try
{ -1 sqrt } try
{ 0 ln } try
{ -1 log } try
{ 0 0 atan } try
{ counttomark } try
{ cleartomark } try
{ ] } try
{ >> } try
{ exit } try
{ 1.5 2 idiv } try
{ 1 2.5 mod } try
{ 2.5 1 bitshift } try
{ "abc" cvx 1 get } try
{ /a 1 2 exch roll } try
{ "12x" cvi } try
{ "abc" cvr } try
{ 1 string "abc" copy } try
{ 1 1 [ ] exec } try
{ "x" 1 get } try
{ 1 { } forall } try
{ 1 { } repeat 1 "a" repeat } try
{ -1 { } repeat } try
{ 1 1 "a" { } for } try
{ true { } { } { } ifelse } try
{ 1 { } if } try
{ 3 length } try
{ 1 cvn } try
{ end } try
{ 1 begin } try
{ 1 2 def } try
{ /k undef } try
count ==
