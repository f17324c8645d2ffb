% paths work inside procedures
/getx {.pos.x} def << /pos << /x 3 >> >> getx =
% expect: 3
