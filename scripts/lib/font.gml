% font.gml: a single-stroke font for labels (issue 21.2), every glyph a few polylines on a grid
% 4 units wide and 6 high, so that each stroke is a strut (the frame's own strut machinery makes
% it solid). Every glyph touches its baseline (y = 0), where the label's underline joins the
% glyphs to one another and to the frame. What it has: 0-9, A-Z (a-z are drawn as A-Z), the
% full stop, the slash and the space.
%   font_table   an array indexed by character code: an array of polylines [x0 y0 x1 y1 ...]
%   font_advance the advance from one glyph to the next, in grid units

/font_advance 5.5 def
/font_table 128 array def
/font_g { font_table 3 1 roll put } def   % code [strokes] font_g

32 [ ] font_g
46 [ [ 1.6 0 1.6 0.9 ] ] font_g                                            % .
47 [ [ 0 0 4 6 ] ] font_g                                                  % /
48 [ [ 1 0 3 0 4 1 4 5 3 6 1 6 0 5 0 1 1 0 ] [ 0.6 0.8 3.4 5.2 ] ] font_g  % 0 (slashed, unlike O)
49 [ [ 0.8 4.8 2 6 2 0 ] [ 0.8 0 3.2 0 ] ] font_g                          % 1
50 [ [ 0 5 1 6 3 6 4 5 4 4 0 0 4 0 ] ] font_g                              % 2
51 [ [ 0 5 1 6 3 6 4 5 4 4 3 3 4 2 4 1 3 0 1 0 0 1 ] [ 1.2 3 3 3 ] ] font_g  % 3
52 [ [ 3 0 3 6 0 2 4 2 ] ] font_g                                          % 4
53 [ [ 4 6 0 6 0 3.4 3 3.4 4 2.4 4 1 3 0 0 0 ] ] font_g                    % 5
54 [ [ 3.4 6 1 6 0 5 0 1 1 0 3 0 4 1 4 2.4 3 3.4 0 3.4 ] ] font_g          % 6
55 [ [ 0 6 4 6 1.2 0 ] ] font_g                                            % 7
56 [ [ 1 3 0 4 0 5 1 6 3 6 4 5 4 4 3 3 1 3 0 2 0 1 1 0 3 0 4 1 4 2 3 3 ] ] font_g  % 8
57 [ [ 4 2.6 1 2.6 0 3.6 0 5 1 6 3 6 4 5 4 1 3 0 0.6 0 ] ] font_g          % 9
65 [ [ 0 0 0 4 2 6 4 4 4 0 ] [ 0 3 4 3 ] ] font_g                          % A
66 [ [ 0 0 0 6 3 6 4 5 4 4 3 3 0 3 ] [ 3 3 4 2 4 1 3 0 0 0 ] ] font_g      % B
67 [ [ 4 5 3 6 1 6 0 5 0 1 1 0 3 0 4 1 ] ] font_g                          % C
68 [ [ 0 0 0 6 2 6 4 4 4 2 2 0 0 0 ] ] font_g                              % D
69 [ [ 4 6 0 6 0 0 4 0 ] [ 0 3 3 3 ] ] font_g                              % E
70 [ [ 4 6 0 6 0 0 ] [ 0 3 3 3 ] ] font_g                                  % F
71 [ [ 4 5 3 6 1 6 0 5 0 1 1 0 3 0 4 1 4 3 2 3 ] ] font_g                  % G
72 [ [ 0 0 0 6 ] [ 4 0 4 6 ] [ 0 3 4 3 ] ] font_g                          % H
73 [ [ 1 6 3 6 ] [ 2 6 2 0 ] [ 1 0 3 0 ] ] font_g                          % I
74 [ [ 4 6 4 1 3 0 1 0 0 1 ] ] font_g                                      % J
75 [ [ 0 0 0 6 ] [ 4 6 0 2 ] [ 1 3 4 0 ] ] font_g                          % K
76 [ [ 0 6 0 0 4 0 ] ] font_g                                              % L
77 [ [ 0 0 0 6 2 3 4 6 4 0 ] ] font_g                                      % M
78 [ [ 0 0 0 6 4 0 4 6 ] ] font_g                                          % N
79 [ [ 1 0 3 0 4 1 4 5 3 6 1 6 0 5 0 1 1 0 ] ] font_g                      % O
80 [ [ 0 0 0 6 3 6 4 5 4 4 3 3 0 3 ] ] font_g                              % P
81 [ [ 1 0 3 0 4 1 4 5 3 6 1 6 0 5 0 1 1 0 ] [ 2.5 1.5 4 0 ] ] font_g      % Q
82 [ [ 0 0 0 6 3 6 4 5 4 4 3 3 0 3 ] [ 2 3 4 0 ] ] font_g                  % R
83 [ [ 4 5 3 6 1 6 0 5 0 4 1 3 3 3 4 2 4 1 3 0 1 0 0 1 ] ] font_g          % S
84 [ [ 0 6 4 6 ] [ 2 6 2 0 ] ] font_g                                      % T
85 [ [ 0 6 0 1 1 0 3 0 4 1 4 6 ] ] font_g                                  % U
86 [ [ 0 6 2 0 4 6 ] ] font_g                                              % V
87 [ [ 0 6 1 0 2 3 3 0 4 6 ] ] font_g                                      % W
88 [ [ 0 0 4 6 ] [ 0 6 4 0 ] ] font_g                                      % X
89 [ [ 0 6 2 3 4 6 ] [ 2 3 2 0 ] ] font_g                                  % Y
90 [ [ 0 6 4 6 0 0 4 0 ] ] font_g                                          % Z
97 1 122 { dup 32 sub font_table exch get font_g } for                     % a-z as A-Z

% string font_missing -> string: the characters the font does not have ("" when none)
/font_missing {
  usereg !s
  "" :s { !ch :ch 128 lt { font_table :ch get null eq } { true } ifelse {
      1 string dup 0 :ch 255 min put concat } if } forall
} def

% string height font_strokes -> [[p0 p1] ...] width: the text's strokes as 2D segments, x to
% the right and y up from the left end of the baseline, for letters height mm tall, and the
% text's width (mm, from the first glyph's left to the last one's right)
/font_strokes {
  usereg !ht !s
  :ht 6 div !u
  0 !x
  [ :s { !ch
      font_table :ch get { !pl
        0 2 :pl length 4 sub { !k
          [ :pl :k get :x add :u mul :pl :k 1 add get :u mul vector2
            :pl :k 2 add get :x add :u mul :pl :k 3 add get :u mul vector2 ]
        } for
      } forall
      :x font_advance add !x
  } forall ]
  :x font_advance sub 4 add :u mul
} def
