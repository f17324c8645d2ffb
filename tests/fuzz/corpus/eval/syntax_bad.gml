1 2 (hello world) } "unterminated
