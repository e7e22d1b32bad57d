 i 0, 1, 0, 0AML:1.
,-0-  01]distortion_m‡ÿÿÿÿ plump_bs: 2
  cols: c“