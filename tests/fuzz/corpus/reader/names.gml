/lit //add //nosuch !reg :reg ! : .a.b.c .a..b . .5 a.b [ ] << >> < > { } }
