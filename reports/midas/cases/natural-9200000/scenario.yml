# generated from seed 9200000
name: natural-9200000
description: generated from seed 9200000
seed: 9200000
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - 0.02359301314109856
    - -0.12208158456824258
    - 0.39723989237335455
    look_at:
    - 0.5994746594636066
    - -0.022522109598009266
    - 0.02
    sway_deg: 1.0
    sway_hz: 0.3
  camera: pupil-core-world-1280x720
robot:
  scene: user.yml
  pictograms: true
  camera: d455-640x480
  arm:
    camera_look_at:
      eye:
      - 0.10010332295648017
      - -0.16440613970230036
      - 0.3503725797313575
      target:
      - 0.5670754280602215
      - -0.007835294427039799
      - 0.0
  hand_eye:
    translation:
    - 0.0
    - 0.032
    - 0.058
    rpy_deg:
    - 0.0
    - 0.0
    - -90.0
gaze:
  bias_deg: 0.55
  jitter_deg: 0.1
  confidence: 0.95
  looks:
  - target: point:0.2808,0.2096,0.0664
    hold_s: 2.2524722230735503
  - target: point:0.8318,0.1181,0.0000
    hold_s: 0.230716929218714
  - target: point:0.8604,-0.0460,0.0000
    hold_s: 0.19163107154486447
  - target: point:0.8889,-0.2101,0.0000
    hold_s: 0.3582644166674418
  - target: point:0.9175,-0.3741,0.0000
    hold_s: 0.24406486729284999
  - target: point:0.5665,-0.4129,0.0000
    hold_s: 0.3778801067057685
  - target: point:0.5320,-0.3356,0.0000
    hold_s: 0.23561661931761782
  - target: point:0.4975,-0.2583,0.0000
    hold_s: 0.18218529742789863
  - target: point:0.4629,-0.1811,0.0000
    hold_s: 0.3693941825784405
  - target: point:0.4284,-0.1038,0.0000
    hold_s: 0.3864039555479113
  - target: point:0.3938,-0.0265,0.0000
    hold_s: 0.31837910324650587
  - target: point:0.2808,0.0880,0.0379
    hold_s: 2.3224369972463443
  - target: pictogram:o2
    hold_s: 0.2867767409359405
  - target: away
    hold_s: 0.8810942547704042
  - target: pictogram:o1
    hold_s: 1.7152641638900483
  - target: point:0.4281,-0.0853,0.1478
    hold_s: 2.1528713742679453
  - target: pictogram:o2
    hold_s: 0.9149786319964224
  - target: pictogram:o1
    hold_s: 0.32379565666531607
  - target: away
    hold_s: 2.588822784993007
  - target: point:0.3103,-0.1968,0.0000
    hold_s: 0.25968019467376285
  - target: point:0.3640,-0.1056,0.0000
    hold_s: 0.24069796337270977
  - target: point:0.4177,-0.0144,0.0000
    hold_s: 0.36543934015948343
  - target: point:0.4714,0.0768,0.0000
    hold_s: 0.30844394288593424
  - target: point:0.5251,0.1679,0.0000
    hold_s: 0.28268047492599996
  - target: point:0.5789,0.2591,0.0000
    hold_s: 0.20953767618683442
  - target: point:0.6326,0.3503,0.0000
    hold_s: 0.37599093648869253
  - target: pictogram:o0
    hold_s: 1.5352229816944376
  - target: pictogram:o2
    hold_s: 2.3576141283891374
  - target: away
    hold_s: 0.503716657085667
  - target: point:0.7836,0.3710,0.1686
    hold_s: 1.3861548132297212
  - target: point:0.6005,-0.4216,0.1675
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 1.4
  - target: point:0.6005,-0.4216,0.1675
    hold_s: 0.5
  - target: pictogram:o2
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: away
    hold_s: 2.0669352144198108
  - target: pictogram:o2
    hold_s: 0.9135118163271894
  - target: pictogram:o2
    hold_s: 1.0137132609824797
  - target: point:0.7816,0.0545,0.0000
    hold_s: 0.3900265395729904
  - target: point:0.7859,-0.0059,0.0000
    hold_s: 0.2443097830020058
  - target: point:0.7901,-0.0663,0.0000
    hold_s: 0.292598548839779
  - target: point:0.7943,-0.1268,0.0000
    hold_s: 0.3282028156775215
  - target: point:0.7985,-0.1872,0.0000
    hold_s: 0.3005739699327922
  - target: point:0.8027,-0.2476,0.0000
    hold_s: 0.21383612673537813
  - target: pictogram:o0
    hold_s: 0.4187891279576522
  - target: point:0.4281,-0.0813,0.1207
    hold_s: 0.7777262777000158
  - target: pictogram:o2
    hold_s: 0.48795956123315287
  - target: point:0.7251,-0.2023,0.0000
    hold_s: 0.33675968783693055
  - target: point:0.8504,-0.3351,0.0000
    hold_s: 0.3832212038555166
  - target: point:0.9758,-0.4679,0.0000
    hold_s: 0.1811432920229906
  - target: point:0.4281,-0.0784,0.1466
    hold_s: 1.6049429397223003
  - target: point:0.3430,0.3545,0.0000
    hold_s: 0.2586260634510558
  - target: point:0.3441,0.2707,0.0000
    hold_s: 0.3428845222588818
  - target: point:0.3453,0.1869,0.0000
    hold_s: 0.25166541961742533
  - target: point:0.3465,0.1031,0.0000
    hold_s: 0.2229147433280308
  - target: point:0.3476,0.0193,0.0000
    hold_s: 0.2763264687029413
  - target: point:0.7822,-0.2459,0.0000
    hold_s: 0.3892550214963285
  - target: point:0.7062,-0.1625,0.0000
    hold_s: 0.2502096050858985
  - target: point:0.6303,-0.0791,0.0000
    hold_s: 0.27059279952328347
  - target: point:0.5544,0.0044,0.0000
    hold_s: 0.30000905115009735
  - target: point:0.4784,0.0878,0.0000
    hold_s: 0.3864635757732903
  - target: away
    hold_s: 1.8396287941575689
  - target: pictogram:o2
    hold_s: 0.5110923127348853
  - target: pictogram:o3
    hold_s: 2.0532603902300726
  - target: away
    hold_s: 0.9888842565299992
  - target: pictogram:o1
    hold_s: 1.381578712726161
  - target: point:0.8569,0.1213,0.0000
    hold_s: 0.3989232125593769
  - target: point:0.8624,0.1493,0.0000
    hold_s: 0.3741335403043796
  - target: point:0.8680,0.1774,0.0000
    hold_s: 0.2566082273760443
  - target: pictogram:o2
    hold_s: 1.9676046222820283
  - target: pictogram:o3
    hold_s: 1.7355246590499944
  - target: point:0.9134,0.3192,0.0000
    hold_s: 0.2579987313246129
  - target: point:0.8656,0.2671,0.0000
    hold_s: 0.2479626033370979
  - target: point:0.8179,0.2150,0.0000
    hold_s: 0.31618788423487365
  - target: point:0.7701,0.1629,0.0000
    hold_s: 0.2468926390122399
  - target: point:0.7223,0.1108,0.0000
    hold_s: 0.24404207471542105
  - target: point:0.6746,0.0587,0.0000
    hold_s: 0.2698826975495151
  - target: point:0.6268,0.0066,0.0000
    hold_s: 0.3676996686402245
  - target: away
    hold_s: 2.147991342424773
  - target: object:o3
    hold_s: 2.410422639664171
  - target: point:0.7836,0.3060,0.2600
    hold_s: 0.4
  - target: pictogram:o3
    hold_s: 1.4
  - target: point:0.7836,0.3060,0.2600
    hold_s: 0.5
  - target: pictogram:o3
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o2
    hold_s: 0.7446526711237951
  - target: pictogram:o3
    hold_s: 1.3381671011837613
  - target: pictogram:o0
    hold_s: 0.2554055927360599
  - target: pictogram:o3
    hold_s: 0.2560881227791515
  - target: point:0.8466,0.1830,0.0000
    hold_s: 0.3737379227664508
  - target: point:0.7525,0.2059,0.0000
    hold_s: 0.38602752995875944
  - target: point:0.6584,0.2289,0.0000
    hold_s: 0.29503997658143566
  - target: point:0.5643,0.2518,0.0000
    hold_s: 0.336137377214138
  - target: point:0.4701,0.2747,0.0000
    hold_s: 0.18277214754495144
  - target: point:0.3760,0.2977,0.0000
    hold_s: 0.2089683924189618
  - target: point:0.2819,0.3206,0.0000
    hold_s: 0.3372679759721714
  - target: object:o0
    hold_s: 1.9232495706829342
  - target: point:0.7253,0.1771,0.0000
    hold_s: 0.3328296127772503
  - target: point:0.7609,0.0711,0.0000
    hold_s: 0.23611993423497674
  - target: point:0.7965,-0.0349,0.0000
    hold_s: 0.22107297504216927
  - target: point:0.8321,-0.1409,0.0000
    hold_s: 0.35970146325113145
  - target: point:0.8677,-0.2469,0.0000
    hold_s: 0.3644421263025409
  - target: point:0.9034,-0.3529,0.0000
    hold_s: 0.2614261082136598
  - target: point:0.9390,-0.4588,0.0000
    hold_s: 0.36296840976792655
  - target: point:0.6151,-0.1715,0.0000
    hold_s: 0.3810779369292021
  - target: point:0.5356,0.0032,0.0000
    hold_s: 0.28029288312560163
  - target: point:0.4562,0.1779,0.0000
    hold_s: 0.32258938760391664
  - target: point:0.3767,0.3525,0.0000
    hold_s: 0.3862758177827008
  - target: point:0.9029,0.4245,0.0000
    hold_s: 0.2764552883338707
  - target: point:0.7986,0.4154,0.0000
    hold_s: 0.37496390622918824
  - target: point:0.6944,0.4063,0.0000
    hold_s: 0.203496936258306
  - target: point:0.5901,0.3973,0.0000
    hold_s: 0.30241411342272306
  - target: point:0.4858,0.3882,0.0000
    hold_s: 0.30924975344174865
  - target: point:0.3815,0.3791,0.0000
    hold_s: 0.2693824892758287
  - target: point:0.2772,0.3700,0.0000
    hold_s: 0.3217926857898157
  - target: pictogram:o1
    hold_s: 1.6344338612093667
  - target: pictogram:o3
    hold_s: 0.7815907621486127
  - target: point:0.6005,-0.5009,0.0656
    hold_s: 1.8868175184446565
  - target: point:0.4192,-0.1534,0.0000
    hold_s: 0.2763169400597615
  - target: point:0.4154,-0.0416,0.0000
    hold_s: 0.24734101683026605
  - target: point:0.4117,0.0702,0.0000
    hold_s: 0.27674797648516003
  - target: point:0.4079,0.1819,0.0000
    hold_s: 0.23843133144158313
  - target: point:0.4879,0.3042,0.0000
    hold_s: 0.29835050144186215
  - target: point:0.4713,0.2877,0.0000
    hold_s: 0.24651099316453068
  - target: point:0.4547,0.2711,0.0000
    hold_s: 0.30812933255461666
  - target: point:0.4381,0.2546,0.0000
    hold_s: 0.32141428082593787
  - target: point:0.4215,0.2380,0.0000
    hold_s: 0.23463095157244276
  - target: point:0.4048,0.2215,0.0000
    hold_s: 0.22479380148086534
  - target: point:0.3882,0.2049,0.0000
    hold_s: 0.39744986193615117
  - target: away
    hold_s: 2.846409568319389
  - target: point:0.8468,0.3444,0.0000
    hold_s: 0.26705698377246456
  - target: point:0.7350,0.3138,0.0000
    hold_s: 0.36700750082740874
  - target: point:0.6231,0.2831,0.0000
    hold_s: 0.23415550384555023
  - target: point:0.5113,0.2525,0.0000
    hold_s: 0.18256573059178702
  - target: point:0.3995,0.2218,0.0000
    hold_s: 0.37820947905097657
  - target: point:0.2876,0.1911,0.0000
    hold_s: 0.3821338587901971
  - target: pictogram:o3
    hold_s: 0.2531103422578038
  - target: point:0.6047,0.4250,0.0000
    hold_s: 0.39388517905640974
  - target: point:0.6764,0.4413,0.0000
    hold_s: 0.393046545505523
  - target: point:0.7481,0.4576,0.0000
    hold_s: 0.359009837562726
  - target: point:0.8199,0.4739,0.0000
    hold_s: 0.24367245831359896
  - target: point:0.8916,0.4902,0.0000
    hold_s: 0.32092739751846755
  - target: point:0.9633,0.5065,0.0000
    hold_s: 0.28615101987847025
  - target: point:0.2808,0.1590,0.1478
    hold_s: 0.4
  - target: pictogram:o1
    hold_s: 1.4
  - target: point:0.2808,0.1590,0.1478
    hold_s: 0.5
  - target: pictogram:o1
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.5398,-0.2589,0.0000
    hold_s: 0.2984061317542031
  - target: point:0.5698,-0.0888,0.0000
    hold_s: 0.3269252747977933
  - target: point:0.5997,0.0814,0.0000
    hold_s: 0.21769861994126094
  - target: point:0.6297,0.2515,0.0000
    hold_s: 0.31860311206801206
  - target: point:0.6597,0.4217,0.0000
    hold_s: 0.3531465453978898
  - target: away
    hold_s: 2.8209290344540663
  - target: object:o2
    hold_s: 1.2433715342230167
  - target: pictogram:o2
    hold_s: 1.5818102620971635
  - target: pictogram:o0
    hold_s: 1.2169584074978352
  - target: pictogram:o3
    hold_s: 0.9558678087610484
  - target: point:0.4645,0.2558,0.0000
    hold_s: 0.30422050738599193
  - target: point:0.4185,0.2587,0.0000
    hold_s: 0.20288149477847692
  - target: point:0.3724,0.2616,0.0000
    hold_s: 0.269798142870713
  - target: point:0.3264,0.2645,0.0000
    hold_s: 0.30790415572619784
  - target: point:0.2804,0.2674,0.0000
    hold_s: 0.1917788626819561
  - target: point:0.7689,0.0773,0.0000
    hold_s: 0.26381575752130143
  - target: point:0.7521,0.0655,0.0000
    hold_s: 0.2633400394944644
  - target: point:0.7352,0.0537,0.0000
    hold_s: 0.39513929501383227
  - target: point:0.7183,0.0419,0.0000
    hold_s: 0.3204507314471111
  - target: point:0.7015,0.0301,0.0000
    hold_s: 0.3753349519624115
  - target: pictogram:o0
    hold_s: 1.860331119602824
  - target: pictogram:o2
    hold_s: 0.5528494658081017
  - target: point:0.7980,-0.1008,0.0000
    hold_s: 0.3786729656880957
  - target: point:0.6992,-0.0617,0.0000
    hold_s: 0.25594561705460067
  - target: point:0.6003,-0.0226,0.0000
    hold_s: 0.3806920257764551
  - target: point:0.5014,0.0164,0.0000
    hold_s: 0.21155499651906842
  - target: point:0.4026,0.0555,0.0000
    hold_s: 0.19685731511453675
  - target: point:0.3037,0.0946,0.0000
    hold_s: 0.3438011889368525
  - target: point:0.7210,-0.1927,0.0000
    hold_s: 0.24256847031611659
  - target: point:0.7214,-0.2197,0.0000
    hold_s: 0.31554579782095127
  - target: point:0.7219,-0.2467,0.0000
    hold_s: 0.20980882261693584
  - target: point:0.7224,-0.2738,0.0000
    hold_s: 0.37039245375576313
  - target: point:0.7228,-0.3008,0.0000
    hold_s: 0.37932173954521914
  - target: point:0.7233,-0.3278,0.0000
    hold_s: 0.37575458564193986
  - target: point:0.7237,-0.3548,0.0000
    hold_s: 0.34552445963650014
  - target: point:0.7157,0.0630,0.0000
    hold_s: 0.22471475988403128
  - target: point:0.6257,0.0493,0.0000
    hold_s: 0.24383798654156197
  - target: point:0.5358,0.0357,0.0000
    hold_s: 0.3178565612641798
  - target: point:0.4459,0.0220,0.0000
    hold_s: 0.2020998821409886
  - target: point:0.3560,0.0083,0.0000
    hold_s: 0.24225945157541934
  - target: point:0.2661,-0.0054,0.0000
    hold_s: 0.3653645387832677
  - target: point:0.7836,0.2422,0.1203
    hold_s: 1.5132902784168316
  - target: pictogram:o1
    hold_s: 0.5546963845061411
  - target: point:0.5464,-0.1391,0.0000
    hold_s: 0.36214117809106094
  - target: point:0.5971,-0.1661,0.0000
    hold_s: 0.39667718192712126
  - target: point:0.6479,-0.1931,0.0000
    hold_s: 0.21469192002036802
  - target: point:0.6986,-0.2201,0.0000
    hold_s: 0.2762186268453668
  - target: point:0.7494,-0.2471,0.0000
    hold_s: 0.29632993356149334
  - target: point:0.8001,-0.2741,0.0000
    hold_s: 0.2166725146816704
  - target: point:0.4705,0.3304,0.0000
    hold_s: 0.3635492280462356
  - target: point:0.5572,0.2307,0.0000
    hold_s: 0.266288974428028
  - target: point:0.6438,0.1310,0.0000
    hold_s: 0.24885019566746894
  - target: point:0.7305,0.0312,0.0000
    hold_s: 0.25460446004196835
  - target: pictogram:o3
    hold_s: 0.5302413880843249
  - target: pictogram:o0
    hold_s: 0.6181380231925588
  - target: pictogram:o1
    hold_s: 0.4160245586285032
  - target: pictogram:o3
    hold_s: 0.39274365322069393
  - target: object:o3
    hold_s: 1.6492134509461347
  - target: point:0.7679,-0.1498,0.0000
    hold_s: 0.2837604778357408
  - target: point:0.7610,-0.0820,0.0000
    hold_s: 0.23929044701459748
  - target: point:0.7541,-0.0142,0.0000
    hold_s: 0.18648726847777508
  - target: point:0.7471,0.0536,0.0000
    hold_s: 0.37230939355001436
  - target: point:0.7402,0.1214,0.0000
    hold_s: 0.24642875070996756
  - target: point:0.7333,0.1892,0.0000
    hold_s: 0.27829829957672514
  - target: point:0.7263,0.2570,0.0000
    hold_s: 0.3132472301164274
  - target: point:0.2808,0.2100,0.0639
    hold_s: 0.7988040360115063
  - target: pictogram:o2
    hold_s: 0.6280091623870738
  - target: pictogram:o3
    hold_s: 0.5075414686120804
  - target: away
    hold_s: 0.5371228920037715
  - target: point:0.6005,-0.4216,0.1675
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 1.4
  - target: point:0.6005,-0.4216,0.1675
    hold_s: 0.5
  - target: pictogram:o2
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.2808,0.2182,0.0519
    hold_s: 0.8754395124774665
  - target: pictogram:o2
    hold_s: 1.921537376249964
  - target: object:o0
    hold_s: 1.83734001334944
  - target: pictogram:o0
    hold_s: 0.3737367371110467
  - target: pictogram:o0
    hold_s: 0.4160961843853954
  - target: point:0.6915,0.3402,0.0000
    hold_s: 0.22638202216427825
  - target: point:0.7376,0.0679,0.0000
    hold_s: 0.27403147334976663
  - target: point:0.7838,-0.2044,0.0000
    hold_s: 0.36903182762973497
  - target: point:0.8299,-0.4767,0.0000
    hold_s: 0.3743662670107297
  - target: away
    hold_s: 2.1539229793900776
  - target: away
    hold_s: 2.724316486873418
  - target: point:0.9544,-0.0401,0.0000
    hold_s: 0.2693606866106209
  - target: point:0.8915,-0.0040,0.0000
    hold_s: 0.3465717726459227
  - target: point:0.8286,0.0322,0.0000
    hold_s: 0.2664114348749893
  - target: point:0.7657,0.0684,0.0000
    hold_s: 0.2481771172506818
  - target: point:0.7028,0.1046,0.0000
    hold_s: 0.2919799190383166
  - target: pictogram:o2
    hold_s: 0.8653115960081175
  - target: point:0.6005,-0.4851,0.0572
    hold_s: 2.1195939527115426
  - target: pictogram:o0
    hold_s: 0.5767727460663832
  - target: object:o1
    hold_s: 0.6038842791701227
  - target: away
    hold_s: 2.819561535662677
  - target: point:0.8646,-0.4125,0.0000
    hold_s: 0.33011403458616906
  - target: point:0.8910,-0.2088,0.0000
    hold_s: 0.29899269913404786
  - target: point:0.9174,-0.0050,0.0000
    hold_s: 0.2515068224288165
  - target: point:0.9438,0.1987,0.0000
    hold_s: 0.24537343726714478
  - target: point:0.9702,0.4025,0.0000
    hold_s: 0.27143922842402957
  - target: point:0.8152,-0.2850,0.0000
    hold_s: 0.39858507051403974
  - target: point:0.6529,-0.1775,0.0000
    hold_s: 0.23105583604480884
  - target: point:0.4906,-0.0701,0.0000
    hold_s: 0.19888842123367184
  - target: point:0.3283,0.0373,0.0000
    hold_s: 0.24589476739539684
  - target: point:0.9553,0.3577,0.0000
    hold_s: 0.34668489042959105
  - target: point:0.8483,0.2464,0.0000
    hold_s: 0.3362539536023711
  - target: point:0.7413,0.1350,0.0000
    hold_s: 0.3415897159670093
  - target: point:0.6344,0.0237,0.0000
    hold_s: 0.3564285049137521
  - target: point:0.5274,-0.0877,0.0000
    hold_s: 0.21996637018196194
  - target: point:0.4205,-0.1990,0.0000
    hold_s: 0.3322295688535841
  - target: point:0.7177,-0.1265,0.0000
    hold_s: 0.30798482668685045
  - target: point:0.7026,-0.0643,0.0000
    hold_s: 0.3583754695971896
  - target: point:0.6874,-0.0021,0.0000
    hold_s: 0.3006620004790418
  - target: point:0.6722,0.0601,0.0000
    hold_s: 0.25264240006736616
  - target: point:0.6570,0.1224,0.0000
    hold_s: 0.37310747714055836
  - target: point:0.6418,0.1846,0.0000
    hold_s: 0.3286059244956153
  - target: point:0.6266,0.2468,0.0000
    hold_s: 0.3017618448333403
  - target: pictogram:o1
    hold_s: 2.234546739198819
  - target: point:0.4281,-0.1447,0.2600
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.4281,-0.1447,0.2600
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o2
    hold_s: 2.1518181039705793
  - target: point:0.3384,0.0229,0.0000
    hold_s: 0.24798502780321408
  - target: point:0.4059,0.1437,0.0000
    hold_s: 0.20788539681794332
  - target: point:0.4735,0.2646,0.0000
    hold_s: 0.30047990747734654
  - target: point:0.5411,0.3855,0.0000
    hold_s: 0.3192343380397069
  - target: pictogram:o2
    hold_s: 0.36342249993971276
  - target: pictogram:o2
    hold_s: 2.41787173455412
  - target: point:0.3108,0.3094,0.0000
    hold_s: 0.2610824323374978
  - target: point:0.4102,0.1441,0.0000
    hold_s: 0.194206884469782
  - target: point:0.5097,-0.0211,0.0000
    hold_s: 0.24362995720469843
  - target: point:0.6091,-0.1864,0.0000
    hold_s: 0.3885287298215119
  - target: point:0.7085,-0.3517,0.0000
    hold_s: 0.3126259251711913
  - target: point:0.8080,-0.5169,0.0000
    hold_s: 0.23247761665945568
  - target: pictogram:o2
    hold_s: 0.8767848238068441
  - target: point:0.2755,-0.3801,0.0000
    hold_s: 0.23299192043065653
  - target: point:0.4640,-0.2881,0.0000
    hold_s: 0.3886652423241892
  - target: point:0.6526,-0.1961,0.0000
    hold_s: 0.21547893077351898
  - target: point:0.8412,-0.1041,0.0000
    hold_s: 0.2345998469117793
  - target: pictogram:o0
    hold_s: 0.5562398515585193
  - target: point:0.7160,0.4059,0.0000
    hold_s: 0.2002185165726487
  - target: point:0.6061,0.2551,0.0000
    hold_s: 0.3927706992792513
  - target: point:0.4962,0.1042,0.0000
    hold_s: 0.27948955349722376
  - target: point:0.3863,-0.0466,0.0000
    hold_s: 0.2588824830073658
  - target: point:0.2764,-0.1975,0.0000
    hold_s: 0.3035951875533992
  - target: pictogram:o2
    hold_s: 0.6263707436966561
  - target: away
    hold_s: 2.299319900523396
  - target: pictogram:o2
    hold_s: 0.3583782331934824
  - target: pictogram:o3
    hold_s: 1.275914175281622
  - target: point:0.5753,-0.1959,0.0000
    hold_s: 0.32658414253980417
  - target: point:0.6371,-0.1207,0.0000
    hold_s: 0.3389495969273648
  - target: point:0.6989,-0.0456,0.0000
    hold_s: 0.2722220731163977
  - target: point:0.7607,0.0295,0.0000
    hold_s: 0.357981624776706
  - target: point:0.8226,0.1046,0.0000
    hold_s: 0.3159695991527596
  - target: point:0.8844,0.1797,0.0000
    hold_s: 0.3714002661359905
  - target: pictogram:o2
    hold_s: 1.1694905042499881
  - target: pictogram:o2
    hold_s: 0.5487886412933594
  - target: pictogram:o1
    hold_s: 2.064425090961941
  - target: object:o3
    hold_s: 1.1006803607290678
  - target: point:0.7836,0.2402,0.1298
    hold_s: 1.610283034452642
  - target: point:0.6090,-0.4721,0.0000
    hold_s: 0.3435101995628399
  - target: point:0.5692,-0.3952,0.0000
    hold_s: 0.3567183028539117
  - target: point:0.5294,-0.3183,0.0000
    hold_s: 0.221383714208836
  - target: point:0.4896,-0.2414,0.0000
    hold_s: 0.39903085270914396
  - target: point:0.4497,-0.1646,0.0000
    hold_s: 0.3443016331971508
  - target: point:0.4099,-0.0877,0.0000
    hold_s: 0.3663369252799
  - target: pictogram:o0
    hold_s: 0.5645137028027861
  - target: pictogram:o0
    hold_s: 1.4789213365444072
  - target: pictogram:o1
    hold_s: 0.40728238735708666
  - target: pictogram:o3
    hold_s: 0.28219614968343887
  - target: point:0.9048,0.1383,0.0000
    hold_s: 0.2917799751975447
  - target: point:0.8709,0.1179,0.0000
    hold_s: 0.3028923926369627
  - target: point:0.8370,0.0974,0.0000
    hold_s: 0.19563004724798264
  - target: point:0.8031,0.0769,0.0000
    hold_s: 0.28012312009823837
  - target: point:0.7692,0.0565,0.0000
    hold_s: 0.3331791644663955
  - target: point:0.7354,0.0360,0.0000
    hold_s: 0.2914798913230604
  - target: point:0.7015,0.0155,0.0000
    hold_s: 0.20702392070513975
  - target: point:0.2808,0.1590,0.1478
    hold_s: 0.4
  - target: pictogram:o1
    hold_s: 1.4
  - target: point:0.2808,0.1590,0.1478
    hold_s: 0.5
  - target: pictogram:o1
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.5150,0.3421,0.0000
    hold_s: 0.31962167263220115
  - target: point:0.5723,0.3562,0.0000
    hold_s: 0.23223080283388847
  - target: point:0.6297,0.3703,0.0000
    hold_s: 0.23993261801092075
  - target: point:0.6870,0.3844,0.0000
    hold_s: 0.27482559933501
  - target: point:0.7443,0.3986,0.0000
    hold_s: 0.20086266741261263
  - target: point:0.8017,0.4127,0.0000
    hold_s: 0.35193332236784997
  - target: point:0.8590,0.4268,0.0000
    hold_s: 0.2326967247492572
  - target: away
    hold_s: 1.7418903002358048
  - target: point:0.7436,-0.4644,0.0000
    hold_s: 0.27046232860044317
  - target: point:0.6868,-0.3357,0.0000
    hold_s: 0.2170201603054812
  - target: point:0.6301,-0.2069,0.0000
    hold_s: 0.3123139390974421
  - target: point:0.5734,-0.0782,0.0000
    hold_s: 0.21769390871957447
  - target: object:o1
    hold_s: 0.6171284902164667
  - target: pictogram:o3
    hold_s: 0.6688715472282458
  - target: point:0.8168,-0.2961,0.0000
    hold_s: 0.23091653723320016
  - target: point:0.6255,-0.0606,0.0000
    hold_s: 0.3449479507819361
  - target: point:0.4341,0.1750,0.0000
    hold_s: 0.36817676331352567
  - target: pictogram:o1
    hold_s: 0.7056222575135981
  - target: object:o0
    hold_s: 2.1101361105437357
  - target: point:0.3396,-0.0969,0.0000
    hold_s: 0.3123111422214756
  - target: point:0.6357,0.1891,0.0000
    hold_s: 0.32583836668802224
  - target: point:0.9318,0.4752,0.0000
    hold_s: 0.271487823485776
  - target: point:0.8884,0.2179,0.0000
    hold_s: 0.2741985115244795
  - target: point:0.8291,0.1361,0.0000
    hold_s: 0.2334098853895076
  - target: point:0.7698,0.0543,0.0000
    hold_s: 0.31583835319397974
  - target: point:0.7105,-0.0276,0.0000
    hold_s: 0.38650325155104726
  - target: point:0.6512,-0.1094,0.0000
    hold_s: 0.2675629079111403
  - target: point:0.5919,-0.1912,0.0000
    hold_s: 0.245087274230064
  - target: point:0.5326,-0.2731,0.0000
    hold_s: 0.23868637346529847
  - target: point:0.5351,0.1859,0.0000
    hold_s: 0.3707891660585224
  - target: point:0.5403,0.1983,0.0000
    hold_s: 0.18363775092515439
  - target: point:0.5455,0.2107,0.0000
    hold_s: 0.39913205581729483
  - target: point:0.5508,0.2231,0.0000
    hold_s: 0.3936472888857253
  - target: point:0.4994,0.2644,0.0000
    hold_s: 0.2703190924589719
  - target: point:0.5905,0.1843,0.0000
    hold_s: 0.27654546781550826
  - target: point:0.6816,0.1043,0.0000
    hold_s: 0.3049545439685612
  - target: point:0.7726,0.0242,0.0000
    hold_s: 0.2790782879164504
  - target: point:0.8637,-0.0559,0.0000
    hold_s: 0.18372507477512925
  - target: point:0.9548,-0.1359,0.0000
    hold_s: 0.2652220487707142
  - target: object:o3
    hold_s: 2.1210108289264227
  - target: pictogram:o0
    hold_s: 0.8131595881701641
  - target: object:o0
    hold_s: 1.0993420835248628
  - target: point:0.8182,0.4038,0.0000
    hold_s: 0.33634270885676737
  - target: point:0.7518,0.3012,0.0000
    hold_s: 0.25097478827933034
  - target: point:0.6854,0.1985,0.0000
    hold_s: 0.21287706822926056
  - target: point:0.6190,0.0959,0.0000
    hold_s: 0.2653232158771468
  - target: point:0.5526,-0.0068,0.0000
    hold_s: 0.20136833847887076
  - target: object:o0
    hold_s: 2.448010524829572
  - target: away
    hold_s: 0.9321407242099302
  - target: pictogram:o1
    hold_s: 0.7006166098216514
  - target: away
    hold_s: 1.0051791024919299
  - target: pictogram:o1
    hold_s: 0.3041056286962974
  - target: point:0.6005,-0.4216,0.1675
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 1.4
  - target: point:0.6005,-0.4216,0.1675
    hold_s: 0.5
  - target: pictogram:o2
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o3
    hold_s: 2.1435190587490354
  - target: pictogram:o2
    hold_s: 0.6737465853005177
  - target: pictogram:o1
    hold_s: 0.43054244380583784
  - target: pictogram:o3
    hold_s: 0.6995013316470609
  - target: point:0.4281,-0.2106,0.1520
    hold_s: 1.701335120988828
  - target: pictogram:o1
    hold_s: 1.605748368366918
  - target: pictogram:o1
    hold_s: 2.0068328249293583
  - target: pictogram:o0
    hold_s: 1.1010637846782292
  - target: pictogram:o2
    hold_s: 1.0150789471987491
  - target: pictogram:o3
    hold_s: 0.7462673277089413
  - target: away
    hold_s: 1.4156301500155135
  - target: object:o3
    hold_s: 1.917408543586095
  - target: point:0.2808,0.0875,0.0343
    hold_s: 1.9376897997420348
  - target: point:0.9486,0.4723,0.0000
    hold_s: 0.3213090208748004
  - target: point:0.9208,0.2614,0.0000
    hold_s: 0.36341589714618716
  - target: point:0.8930,0.0506,0.0000
    hold_s: 0.3012411959270549
  - target: point:0.8652,-0.1603,0.0000
    hold_s: 0.2929293918840019
  - target: point:0.8374,-0.3712,0.0000
    hold_s: 0.36204228102471836
  - target: point:0.6134,0.2056,0.0000
    hold_s: 0.20201466913357116
  - target: point:0.6048,0.1519,0.0000
    hold_s: 0.3264414264950224
  - target: point:0.5962,0.0982,0.0000
    hold_s: 0.3246701418991196
  - target: point:0.5877,0.0445,0.0000
    hold_s: 0.18363332710163302
  - target: point:0.5791,-0.0092,0.0000
    hold_s: 0.32735611806068077
  - target: point:0.5705,-0.0629,0.0000
    hold_s: 0.34462919150884247
  - target: pictogram:o2
    hold_s: 1.4230251717120164
  - target: point:0.2808,0.2226,0.0455
    hold_s: 1.0162898557617637
  - target: pictogram:o0
    hold_s: 2.004324636366106
  - target: point:0.8164,0.2025,0.0000
    hold_s: 0.29888163694200737
  - target: point:0.8104,0.2193,0.0000
    hold_s: 0.3782741756796061
  - target: point:0.8044,0.2362,0.0000
    hold_s: 0.2992470661566505
  - target: point:0.7983,0.2530,0.0000
    hold_s: 0.2504154376588571
  - target: point:0.7923,0.2698,0.0000
    hold_s: 0.302793181079414
  - target: point:0.7863,0.2867,0.0000
    hold_s: 0.27339664860185653
  - target: pictogram:o1
    hold_s: 1.4539721135826777
  - target: pictogram:o1
    hold_s: 1.4409323892770658
  - target: pictogram:o1
    hold_s: 1.867740421851679
  - target: point:0.4281,-0.1447,0.2600
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.4281,-0.1447,0.2600
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.4281,-0.0987,0.1403
    hold_s: 0.5539509220025913
  - target: pictogram:o1
    hold_s: 0.368574129198315
  - target: pictogram:o2
    hold_s: 0.4027688911644743
  - target: object:o3
    hold_s: 0.5502170098474588
  - target: pictogram:o0
    hold_s: 1.7141328812327106
  - target: pictogram:o3
    hold_s: 0.40325736433490056
  - target: point:0.2973,0.1344,0.0000
    hold_s: 0.2414862820354933
  - target: point:0.4100,0.1176,0.0000
    hold_s: 0.27040186395983734
  - target: point:0.5227,0.1009,0.0000
    hold_s: 0.20408807592182485
  - target: point:0.6353,0.0842,0.0000
    hold_s: 0.3584461735700899
  - target: point:0.7480,0.0674,0.0000
    hold_s: 0.20963738438501112
  - target: point:0.8606,0.0507,0.0000
    hold_s: 0.344764790077702
  - target: point:0.9733,0.0339,0.0000
    hold_s: 0.26129778012636745
  - target: point:0.9684,0.0752,0.0000
    hold_s: 0.2430017934952097
  - target: point:0.9381,-0.0550,0.0000
    hold_s: 0.323265982625384
  - target: point:0.9078,-0.1851,0.0000
    hold_s: 0.22649090894724985
  - target: pictogram:o2
    hold_s: 0.4420347425273521
  - target: point:0.5120,0.3356,0.0000
    hold_s: 0.37335976272809035
  - target: point:0.4904,0.1373,0.0000
    hold_s: 0.3433203486345533
  - target: point:0.4688,-0.0610,0.0000
    hold_s: 0.3439067783254146
  - target: point:0.4472,-0.2593,0.0000
    hold_s: 0.28281271565395816
  - target: point:0.4256,-0.4576,0.0000
    hold_s: 0.36951898128020777
  - target: pictogram:o0
    hold_s: 0.579052755899325
  - target: point:0.4394,-0.0352,0.0000
    hold_s: 0.37720803943937087
  - target: point:0.5282,0.0097,0.0000
    hold_s: 0.30336631255375507
  - target: point:0.6171,0.0546,0.0000
    hold_s: 0.3987541909132475
  - target: point:0.7059,0.0995,0.0000
    hold_s: 0.27655473983523543
  - target: point:0.7948,0.1443,0.0000
    hold_s: 0.1976873632673812
  - target: point:0.8836,0.1892,0.0000
    hold_s: 0.30556767126671097
  - target: point:0.7707,-0.0689,0.0000
    hold_s: 0.25151709119787835
  - target: point:0.6766,-0.0707,0.0000
    hold_s: 0.35132862216305405
  - target: point:0.5825,-0.0724,0.0000
    hold_s: 0.3416352015169878
  - target: point:0.4884,-0.0742,0.0000
    hold_s: 0.18605979176728762
  - target: point:0.3943,-0.0760,0.0000
    hold_s: 0.2402892725563317
  - target: point:0.3002,-0.0778,0.0000
    hold_s: 0.3003373576198922
  - target: pictogram:o2
    hold_s: 0.4799192537094614
  - target: object:o2
    hold_s: 1.0719402424904885
  - target: point:0.3928,-0.4253,0.0000
    hold_s: 0.2931662399218576
  - target: point:0.6660,-0.0283,0.0000
    hold_s: 0.2209501948586793
  - target: point:0.9393,0.3687,0.0000
    hold_s: 0.38231472818814816
  - target: object:o2
    hold_s: 1.8736154580975868
  - target: point:0.4447,-0.0398,0.0000
    hold_s: 0.34979287032470086
  - target: point:0.4898,-0.1152,0.0000
    hold_s: 0.35637708028109544
  - target: point:0.5349,-0.1906,0.0000
    hold_s: 0.3650312675410329
  - target: point:0.5800,-0.2660,0.0000
    hold_s: 0.2377006030846575
  - target: point:0.6252,-0.3414,0.0000
    hold_s: 0.3981995453013048
  - target: point:0.6703,-0.4168,0.0000
    hold_s: 0.3984368486684769
  - target: point:0.7154,-0.4922,0.0000
    hold_s: 0.18538128606570972
  - target: object:o1
    hold_s: 1.2506623609518384
  - target: pictogram:o0
    hold_s: 1.653028389439076
  - target: point:0.6005,-0.3554,0.0844
    hold_s: 1.3504517461173489
  - target: object:o3
    hold_s: 0.39728973178059335
  - target: point:0.4688,0.0704,0.0000
    hold_s: 0.18570765678240977
  - target: point:0.4918,-0.1162,0.0000
    hold_s: 0.3426750861828197
  - target: point:0.5148,-0.3029,0.0000
    hold_s: 0.19176206717626906
  - target: point:0.5377,-0.4896,0.0000
    hold_s: 0.2981994452675609
  - target: point:0.2808,0.1590,0.1478
    hold_s: 0.4
  - target: pictogram:o1
    hold_s: 1.4
  - target: point:0.2808,0.1590,0.1478
    hold_s: 0.5
  - target: pictogram:o1
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: away
    hold_s: 0.6000000000000227
  looped: false
selections: 1
