# generated from seed 9200002
name: natural-9200002
description: generated from seed 9200002
seed: 9200002
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.011498744693734825
    - 0.26343020989175014
    - 0.49002428562724365
    look_at:
    - 0.6284774141764943
    - -0.06620205445421795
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
      - 0.13673130574791603
      - -0.0072890644897496415
      - 0.519118017249109
      target:
      - 0.6706746809267126
      - -0.039826582360949006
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
  - target: object:o2
    hold_s: 2.4106917581006946
  - target: object:o1
    hold_s: 0.3224380346208634
  - target: pictogram:o0
    hold_s: 0.7497564437439618
  - target: object:o2
    hold_s: 0.532152017124695
  - target: away
    hold_s: 2.456908502091465
  - target: pictogram:o2
    hold_s: 0.5816493968575299
  - target: point:0.7124,-0.0975,0.0200
    hold_s: 2.3047440388541482
  - target: point:0.7200,-0.2714,0.0000
    hold_s: 0.30450371484890276
  - target: point:0.7563,0.0249,0.0000
    hold_s: 0.18819636609913887
  - target: point:0.7927,0.3212,0.0000
    hold_s: 0.38410253652653525
  - target: point:0.2844,-0.0985,0.0000
    hold_s: 0.271199875776171
  - target: point:0.4405,0.1379,0.0000
    hold_s: 0.26864354541885954
  - target: point:0.5966,0.3743,0.0000
    hold_s: 0.18966125198362938
  - target: pictogram:o0
    hold_s: 0.4128055600542513
  - target: object:o1
    hold_s: 0.6195812287758167
  - target: object:o0
    hold_s: 0.8378277167025514
  - target: pictogram:o0
    hold_s: 0.5300614695818556
  - target: point:0.7124,-0.1040,0.0893
    hold_s: 1.2148205270398191
  - target: pictogram:o0
    hold_s: 1.3472364884217773
  - target: pictogram:o0
    hold_s: 1.1396630935912044
  - target: point:0.7796,0.0779,0.1121
    hold_s: 2.134728467531953
  - target: point:0.7124,0.0417,0.0442
    hold_s: 1.5335583563430468
  - target: away
    hold_s: 0.5226721357129643
  - target: object:o0
    hold_s: 0.8427314383083626
  - target: point:0.7124,-0.0993,0.0398
    hold_s: 1.6323124344904822
  - target: pictogram:o2
    hold_s: 0.4657876148655717
  - target: point:0.6383,-0.1624,0.0000
    hold_s: 0.37702639400851656
  - target: point:0.6388,-0.0885,0.0000
    hold_s: 0.3182572611127804
  - target: point:0.6393,-0.0145,0.0000
    hold_s: 0.2909706153743036
  - target: point:0.6398,0.0594,0.0000
    hold_s: 0.18785574448501702
  - target: point:0.6403,0.1333,0.0000
    hold_s: 0.1848309563492013
  - target: point:0.6408,0.2073,0.0000
    hold_s: 0.3291925653976814
  - target: point:0.6413,0.2812,0.0000
    hold_s: 0.32493054170406105
  - target: pictogram:o0
    hold_s: 0.4387131730542502
  - target: point:0.5320,0.4212,0.0000
    hold_s: 0.2690029417453975
  - target: point:0.5167,0.4006,0.0000
    hold_s: 0.24115392395564805
  - target: point:0.5015,0.3799,0.0000
    hold_s: 0.37066257551167126
  - target: point:0.4862,0.3592,0.0000
    hold_s: 0.2819537615051863
  - target: pictogram:o2
    hold_s: 0.4078779294199337
  - target: point:0.7257,0.4766,0.0000
    hold_s: 0.33394640920477736
  - target: point:0.7935,0.3272,0.0000
    hold_s: 0.37694884541893836
  - target: point:0.8613,0.1778,0.0000
    hold_s: 0.2465821001532096
  - target: point:0.9291,0.0285,0.0000
    hold_s: 0.3277927683555638
  - target: pictogram:o2
    hold_s: 2.256880087211859
  - target: pictogram:o0
    hold_s: 0.5421106904630686
  - target: pictogram:o0
    hold_s: 0.35930595097537676
  - target: object:o1
    hold_s: 0.2478698584688644
  - target: point:0.7124,0.0392,0.0896
    hold_s: 1.9339171037060987
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 1.4
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.5
  - target: pictogram:o2
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o2
    hold_s: 0.6215946210276252
  - target: object:o1
    hold_s: 0.2671136370616446
  - target: point:0.7796,0.2190,0.1177
    hold_s: 2.258345955508569
  - target: object:o1
    hold_s: 0.4578019161490011
  - target: pictogram:o2
    hold_s: 2.193945245252267
  - target: pictogram:o0
    hold_s: 0.6533165301626277
  - target: point:0.5055,-0.4728,0.0000
    hold_s: 0.3150715802107959
  - target: point:0.5072,-0.4570,0.0000
    hold_s: 0.1943436884888359
  - target: point:0.5089,-0.4412,0.0000
    hold_s: 0.35839157744115857
  - target: point:0.5106,-0.4254,0.0000
    hold_s: 0.31668480720140446
  - target: point:0.5122,-0.4096,0.0000
    hold_s: 0.27407809249617454
  - target: point:0.5139,-0.3938,0.0000
    hold_s: 0.31308805800832196
  - target: point:0.5156,-0.3780,0.0000
    hold_s: 0.3199030972460172
  - target: point:0.7796,0.0940,0.1280
    hold_s: 2.152407944056033
  - target: away
    hold_s: 2.783668290592433
  - target: pictogram:o2
    hold_s: 0.4547374747342616
  - target: away
    hold_s: 0.6740139354133428
  - target: pictogram:o2
    hold_s: 1.2151266745931828
  - target: point:0.7899,-0.3948,0.0000
    hold_s: 0.23833817514660688
  - target: point:0.7614,-0.4174,0.0000
    hold_s: 0.3610394979416244
  - target: point:0.7329,-0.4400,0.0000
    hold_s: 0.21596721113086334
  - target: point:0.7044,-0.4626,0.0000
    hold_s: 0.18539950240573574
  - target: point:0.6759,-0.4852,0.0000
    hold_s: 0.285638792192343
  - target: point:0.6473,-0.5078,0.0000
    hold_s: 0.19944670855623592
  - target: away
    hold_s: 2.5570728537130423
  - target: point:0.7124,-0.0840,0.0821
    hold_s: 2.163750006992415
  - target: pictogram:o2
    hold_s: 0.4357527671180168
  - target: point:0.7796,0.1038,0.1168
    hold_s: 1.5545381463683268
  - target: object:o2
    hold_s: 0.5478748622137719
  - target: away
    hold_s: 2.365568357172067
  - target: away
    hold_s: 2.081167698694863
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o0
    hold_s: 0.6711401050312105
  - target: pictogram:o0
    hold_s: 0.5966629869540703
  - target: object:o1
    hold_s: 0.2877492420739975
  - target: point:0.7264,-0.0339,0.0000
    hold_s: 0.39040955299212543
  - target: point:0.5764,0.1816,0.0000
    hold_s: 0.3070791205125254
  - target: point:0.4265,0.3971,0.0000
    hold_s: 0.2629711189841649
  - target: away
    hold_s: 1.0116104886310897
  - target: point:0.8211,-0.3527,0.0000
    hold_s: 0.2220494384339919
  - target: point:0.8195,-0.2295,0.0000
    hold_s: 0.340060397991672
  - target: point:0.8178,-0.1063,0.0000
    hold_s: 0.31121089551557746
  - target: point:0.8162,0.0169,0.0000
    hold_s: 0.18003720128955839
  - target: point:0.8146,0.1401,0.0000
    hold_s: 0.3992669863484609
  - target: point:0.8130,0.2633,0.0000
    hold_s: 0.2390278128992392
  - target: point:0.8114,0.3865,0.0000
    hold_s: 0.24713569859984316
  - target: point:0.6503,-0.2995,0.0000
    hold_s: 0.3100213453917342
  - target: point:0.6291,-0.2696,0.0000
    hold_s: 0.29820455476487173
  - target: point:0.6078,-0.2397,0.0000
    hold_s: 0.39944448238906594
  - target: point:0.5865,-0.2099,0.0000
    hold_s: 0.3485786717967887
  - target: point:0.5653,-0.1800,0.0000
    hold_s: 0.18905856680824745
  - target: point:0.5440,-0.1501,0.0000
    hold_s: 0.38376755183771305
  - target: point:0.7124,-0.0732,0.0420
    hold_s: 0.3042630743071984
  - target: object:o0
    hold_s: 0.48073353209021197
  - target: away
    hold_s: 0.4807370119834061
  - target: away
    hold_s: 0.5490215834985906
  - target: point:0.7796,0.2183,0.1401
    hold_s: 1.9707495013531553
  - target: object:o2
    hold_s: 1.583978832016481
  - target: away
    hold_s: 2.136808612481617
  - target: point:0.5254,0.2210,0.0000
    hold_s: 0.2565718801040878
  - target: point:0.4775,0.0461,0.0000
    hold_s: 0.275319589546119
  - target: point:0.4296,-0.1287,0.0000
    hold_s: 0.21802722680140108
  - target: point:0.3816,-0.3036,0.0000
    hold_s: 0.34760142204949607
  - target: point:0.3337,-0.4785,0.0000
    hold_s: 0.22911644529245478
  - target: away
    hold_s: 2.2719730079296263
  - target: away
    hold_s: 0.6720378055164888
  - target: object:o1
    hold_s: 0.953023955317053
  - target: pictogram:o2
    hold_s: 0.31859398902760694
  - target: pictogram:o0
    hold_s: 1.3148085046742881
  - target: point:0.7796,0.0868,0.1366
    hold_s: 0.3944568626009166
  - target: away
    hold_s: 1.0490235107837682
  - target: pictogram:o0
    hold_s: 1.1510879979558741
  - target: point:0.5057,-0.2252,0.0000
    hold_s: 0.2993075424706264
  - target: point:0.5376,-0.1698,0.0000
    hold_s: 0.2494465905206117
  - target: point:0.5694,-0.1144,0.0000
    hold_s: 0.1820608840753972
  - target: point:0.6012,-0.0591,0.0000
    hold_s: 0.26542136077098344
  - target: point:0.6331,-0.0037,0.0000
    hold_s: 0.39428844004867747
  - target: point:0.6649,0.0516,0.0000
    hold_s: 0.1841602798083716
  - target: point:0.6967,0.1070,0.0000
    hold_s: 0.25017867165073593
  - target: object:o1
    hold_s: 0.15
  - target: pictogram:o0
    hold_s: 0.3314442741877409
  - target: pictogram:o0
    hold_s: 0.7336306272847507
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 1.4
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.5
  - target: pictogram:o2
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: away
    hold_s: 1.5416378103329174
  - target: point:0.7124,-0.0741,0.0817
    hold_s: 2.3537906768044716
  - target: pictogram:o2
    hold_s: 0.7101498878189756
  - target: pictogram:o0
    hold_s: 1.1421022669303533
  - target: pictogram:o0
    hold_s: 1.0016016894915802
  - target: point:0.4858,-0.4060,0.0000
    hold_s: 0.2068547230106608
  - target: point:0.6379,0.0411,0.0000
    hold_s: 0.3468794501733869
  - target: point:0.7900,0.4882,0.0000
    hold_s: 0.21731366167927302
  - target: pictogram:o2
    hold_s: 0.8133448440111979
  - target: point:0.7970,0.1137,0.0000
    hold_s: 0.27247726395084526
  - target: point:0.8129,0.0558,0.0000
    hold_s: 0.2254815718152957
  - target: point:0.8287,-0.0021,0.0000
    hold_s: 0.27742768605535156
  - target: point:0.8445,-0.0600,0.0000
    hold_s: 0.30428964844976064
  - target: point:0.7796,0.2120,0.1403
    hold_s: 0.7641298541886645
  - target: point:0.9381,-0.0846,0.0000
    hold_s: 0.2719243280044241
  - target: point:0.9286,-0.2018,0.0000
    hold_s: 0.3750698427885444
  - target: point:0.9190,-0.3189,0.0000
    hold_s: 0.296486525016214
  - target: away
    hold_s: 1.2009456599081494
  - target: pictogram:o2
    hold_s: 2.304373850758752
  - target: pictogram:o0
    hold_s: 0.4911160738053951
  - target: point:0.7124,-0.0970,0.0317
    hold_s: 2.237927335917118
  - target: point:0.7124,0.0493,0.0892
    hold_s: 2.283035663139687
  - target: pictogram:o2
    hold_s: 0.7069103735678381
  - target: point:0.5565,0.0720,0.0000
    hold_s: 0.1999621855018529
  - target: point:0.5692,0.1299,0.0000
    hold_s: 0.34980284562525965
  - target: point:0.5819,0.1877,0.0000
    hold_s: 0.2606585111449843
  - target: point:0.5947,0.2455,0.0000
    hold_s: 0.24719769126447044
  - target: point:0.6074,0.3033,0.0000
    hold_s: 0.3601670276767761
  - target: point:0.6201,0.3612,0.0000
    hold_s: 0.394537397823738
  - target: pictogram:o2
    hold_s: 1.0319408331566788
  - target: away
    hold_s: 2.100947018709312
  - target: point:0.7730,-0.1179,0.0000
    hold_s: 0.21949781173613966
  - target: point:0.5682,-0.1840,0.0000
    hold_s: 0.31555799041957794
  - target: point:0.3635,-0.2502,0.0000
    hold_s: 0.39227506459448797
  - target: point:0.3719,0.5176,0.0000
    hold_s: 0.30035428470732506
  - target: point:0.5363,0.3284,0.0000
    hold_s: 0.3856471261374018
  - target: point:0.7007,0.1392,0.0000
    hold_s: 0.31976823553116007
  - target: point:0.3557,-0.2039,0.0000
    hold_s: 0.21080078740327832
  - target: point:0.4416,-0.2254,0.0000
    hold_s: 0.309415120750294
  - target: point:0.5276,-0.2468,0.0000
    hold_s: 0.242648571416144
  - target: point:0.6136,-0.2683,0.0000
    hold_s: 0.24309446708950241
  - target: point:0.6996,-0.2897,0.0000
    hold_s: 0.3524668860273329
  - target: point:0.7856,-0.3111,0.0000
    hold_s: 0.2313809113909236
  - target: point:0.8716,-0.3326,0.0000
    hold_s: 0.3787820579281302
  - target: object:o1
    hold_s: 0.29826786795705423
  - target: object:o1
    hold_s: 0.22817731508271752
  - target: point:0.7124,0.0214,0.0446
    hold_s: 1.6650990809694886
  - target: away
    hold_s: 1.6927610038946876
  - target: pictogram:o0
    hold_s: 0.7091697236589978
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.5168,0.2552,0.0000
    hold_s: 0.2093904398009381
  - target: point:0.5660,0.2236,0.0000
    hold_s: 0.2695388622827527
  - target: point:0.6152,0.1920,0.0000
    hold_s: 0.2733265665601541
  - target: point:0.6645,0.1603,0.0000
    hold_s: 0.2398252783054196
  - target: point:0.7137,0.1287,0.0000
    hold_s: 0.39965325294939624
  - target: point:0.7629,0.0971,0.0000
    hold_s: 0.3150076632595733
  - target: point:0.8122,0.0655,0.0000
    hold_s: 0.3879858676882463
  - target: pictogram:o2
    hold_s: 0.6291446299556965
  - target: away
    hold_s: 2.580408836985982
  - target: pictogram:o0
    hold_s: 0.3022029976812711
  - target: pictogram:o0
    hold_s: 1.8695283148892146
  - target: object:o1
    hold_s: 0.2994784177718021
  - target: object:o2
    hold_s: 0.7834383249148121
  - target: object:o0
    hold_s: 2.044164747693899
  - target: pictogram:o0
    hold_s: 0.7184185560336738
  - target: point:0.7019,0.4909,0.0000
    hold_s: 0.34557891794664164
  - target: point:0.7312,0.4918,0.0000
    hold_s: 0.3648077822116755
  - target: point:0.7605,0.4928,0.0000
    hold_s: 0.25774940690500525
  - target: point:0.7898,0.4938,0.0000
    hold_s: 0.3785801782724584
  - target: point:0.8191,0.4947,0.0000
    hold_s: 0.3640178848619178
  - target: away
    hold_s: 2.326656895465611
  - target: away
    hold_s: 0.6272674137981047
  - target: point:0.7270,0.4534,0.0000
    hold_s: 0.3697075898284173
  - target: point:0.6414,0.4000,0.0000
    hold_s: 0.3293721122584095
  - target: point:0.5559,0.3466,0.0000
    hold_s: 0.23375197813258325
  - target: point:0.7124,-0.1008,0.0467
    hold_s: 1.3926352600370748
  - target: point:0.7064,-0.3742,0.0000
    hold_s: 0.35606365193567546
  - target: point:0.7686,-0.1299,0.0000
    hold_s: 0.21178372359382508
  - target: point:0.8308,0.1143,0.0000
    hold_s: 0.2052765906783543
  - target: away
    hold_s: 1.4522301903510448
  - target: pictogram:o0
    hold_s: 0.32776138309677594
  - target: object:o0
    hold_s: 1.4738738069585096
  - target: object:o1
    hold_s: 0.906533525453017
  - target: point:0.7498,-0.3364,0.0000
    hold_s: 0.2947648745943089
  - target: point:0.6915,-0.3544,0.0000
    hold_s: 0.3925867715035153
  - target: point:0.6332,-0.3724,0.0000
    hold_s: 0.27374054352303
  - target: point:0.5749,-0.3904,0.0000
    hold_s: 0.2829455408494244
  - target: point:0.5166,-0.4084,0.0000
    hold_s: 0.3403242263977605
  - target: point:0.4584,-0.4264,0.0000
    hold_s: 0.2797601730221212
  - target: point:0.7796,0.0991,0.1177
    hold_s: 2.1354802894071367
  - target: object:o0
    hold_s: 1.0371428624864507
  - target: object:o1
    hold_s: 0.2226656359651765
  - target: pictogram:o0
    hold_s: 0.726186861023459
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.7124,0.0492,0.0374
    hold_s: 1.917929969572007
  - target: object:o0
    hold_s: 1.412201737633315
  - target: point:0.4869,-0.2908,0.0000
    hold_s: 0.18975892467237093
  - target: point:0.4339,-0.1477,0.0000
    hold_s: 0.24707780342820573
  - target: point:0.3809,-0.0046,0.0000
    hold_s: 0.28825741265120436
  - target: point:0.6778,-0.0926,0.0000
    hold_s: 0.3132937355537597
  - target: point:0.6606,-0.2148,0.0000
    hold_s: 0.3271188829971451
  - target: point:0.6435,-0.3371,0.0000
    hold_s: 0.38187578867748795
  - target: point:0.4923,-0.1385,0.0000
    hold_s: 0.28101429579586096
  - target: point:0.6542,0.0092,0.0000
    hold_s: 0.3586430114711533
  - target: point:0.8161,0.1570,0.0000
    hold_s: 0.29004091988960407
  - target: point:0.9780,0.3048,0.0000
    hold_s: 0.2684118930659842
  - target: pictogram:o0
    hold_s: 0.800643855723701
  - target: away
    hold_s: 2.7069005068336214
  - target: pictogram:o2
    hold_s: 0.5309045258633844
  - target: object:o1
    hold_s: 0.26457048693715834
  - target: point:0.8164,-0.1440,0.0000
    hold_s: 0.18381045240591298
  - target: point:0.7338,-0.1607,0.0000
    hold_s: 0.3401395265913875
  - target: point:0.6512,-0.1774,0.0000
    hold_s: 0.24798929523518315
  - target: point:0.5686,-0.1941,0.0000
    hold_s: 0.3390331316517855
  - target: point:0.4860,-0.2109,0.0000
    hold_s: 0.28002772596114334
  - target: point:0.4033,-0.2276,0.0000
    hold_s: 0.3531831328895956
  - target: point:0.3207,-0.2443,0.0000
    hold_s: 0.3645709368419846
  - target: away
    hold_s: 2.2727316319045388
  - target: point:0.5702,0.1654,0.0000
    hold_s: 0.21477000954993994
  - target: point:0.7079,-0.0836,0.0000
    hold_s: 0.24789379973609776
  - target: point:0.8457,-0.3326,0.0000
    hold_s: 0.3987813383021647
  - target: away
    hold_s: 1.7522941566954304
  - target: pictogram:o2
    hold_s: 1.5803152577137916
  - target: pictogram:o0
    hold_s: 0.5051457371992454
  - target: away
    hold_s: 1.1779783079636585
  - target: pictogram:o0
    hold_s: 1.8251947779981363
  - target: pictogram:o0
    hold_s: 1.8150334362758356
  - target: point:0.7124,-0.0965,0.0635
    hold_s: 1.9869561680091494
  - target: pictogram:o0
    hold_s: 0.4030206256338902
  - target: pictogram:o2
    hold_s: 1.3365207380279935
  - target: away
    hold_s: 2.794291541696161
  - target: away
    hold_s: 0.6729294963700709
  - target: point:0.4272,0.4422,0.0000
    hold_s: 0.24222824673637666
  - target: point:0.4972,0.4204,0.0000
    hold_s: 0.2526000724880182
  - target: point:0.5671,0.3985,0.0000
    hold_s: 0.301209741189455
  - target: point:0.6371,0.3766,0.0000
    hold_s: 0.21055549347635655
  - target: point:0.7070,0.3547,0.0000
    hold_s: 0.21542990303662046
  - target: away
    hold_s: 0.8892559991196729
  - target: point:0.7560,0.1589,0.0000
    hold_s: 0.2911962758002737
  - target: point:0.5602,0.3363,0.0000
    hold_s: 0.3506483169393802
  - target: point:0.3644,0.5137,0.0000
    hold_s: 0.19061592691458554
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.4069,-0.1343,0.0000
    hold_s: 0.3982899999507458
  - target: point:0.4030,-0.0212,0.0000
    hold_s: 0.29043383661244593
  - target: point:0.3990,0.0918,0.0000
    hold_s: 0.39461211868603635
  - target: point:0.3951,0.2048,0.0000
    hold_s: 0.2993404513514773
  - target: point:0.3911,0.3179,0.0000
    hold_s: 0.2577629832587409
  - target: away
    hold_s: 1.9268739621358102
  - target: point:0.7796,0.2274,0.1452
    hold_s: 1.9953178570926775
  - target: point:0.7124,0.0341,0.0665
    hold_s: 1.1582536548680085
  - target: point:0.8166,-0.5069,0.0000
    hold_s: 0.21625446802787263
  - target: point:0.7618,-0.3647,0.0000
    hold_s: 0.30380727976637073
  - target: point:0.7070,-0.2224,0.0000
    hold_s: 0.31130394340337136
  - target: point:0.6522,-0.0802,0.0000
    hold_s: 0.343962337348762
  - target: point:0.5974,0.0621,0.0000
    hold_s: 0.23386499069420397
  - target: point:0.7124,0.0412,0.0754
    hold_s: 0.4590539373290753
  - target: object:o1
    hold_s: 0.15
  - target: object:o1
    hold_s: 0.5768074980919897
  - target: pictogram:o0
    hold_s: 1.702533161611744
  - target: point:0.7542,-0.0481,0.0000
    hold_s: 0.2569524848079833
  - target: point:0.7909,-0.0229,0.0000
    hold_s: 0.3726872723983223
  - target: point:0.8276,0.0022,0.0000
    hold_s: 0.19548819404082873
  - target: point:0.8643,0.0274,0.0000
    hold_s: 0.26159926348119844
  - target: point:0.9010,0.0526,0.0000
    hold_s: 0.2259320059048487
  - target: point:0.9377,0.0777,0.0000
    hold_s: 0.3998238685310318
  - target: point:0.9744,0.1029,0.0000
    hold_s: 0.22011791514492218
  - target: pictogram:o0
    hold_s: 0.36436342742556227
  - target: away
    hold_s: 1.0224730681508687
  - target: pictogram:o2
    hold_s: 0.4104861652764847
  - target: pictogram:o0
    hold_s: 0.5707573948510483
  - target: pictogram:o0
    hold_s: 0.3575184076291108
  - target: point:0.9782,0.3509,0.0000
    hold_s: 0.2264482856420758
  - target: point:0.8804,0.3467,0.0000
    hold_s: 0.28192089213409904
  - target: point:0.7827,0.3425,0.0000
    hold_s: 0.30338992361542255
  - target: point:0.6850,0.3383,0.0000
    hold_s: 0.34927038961973095
  - target: point:0.5872,0.3341,0.0000
    hold_s: 0.36568483470393176
  - target: point:0.4895,0.3299,0.0000
    hold_s: 0.30093983776544087
  - target: point:0.3918,0.3257,0.0000
    hold_s: 0.288477891429933
  - target: pictogram:o0
    hold_s: 0.6451430206996958
  - target: pictogram:o0
    hold_s: 2.4845475363548215
  - target: point:0.2617,0.3925,0.0000
    hold_s: 0.1810848654128245
  - target: point:0.4623,-0.0562,0.0000
    hold_s: 0.3052517865327299
  - target: point:0.6629,-0.5048,0.0000
    hold_s: 0.24224670872594087
  - target: object:o1
    hold_s: 0.18521780554164105
  - target: pictogram:o2
    hold_s: 0.4435291939464866
  - target: point:0.4925,0.2301,0.0000
    hold_s: 0.2643716042820117
  - target: point:0.4927,0.1343,0.0000
    hold_s: 0.23275496147567357
  - target: point:0.4929,0.0385,0.0000
    hold_s: 0.24003533094258617
  - target: point:0.4931,-0.0573,0.0000
    hold_s: 0.3712636524764702
  - target: point:0.4933,-0.1530,0.0000
    hold_s: 0.2488535823771174
  - target: point:0.4935,-0.2488,0.0000
    hold_s: 0.38224705102991163
  - target: away
    hold_s: 0.6337498618926822
  - target: pictogram:o0
    hold_s: 0.594563355031176
  - target: pictogram:o2
    hold_s: 0.640868812920562
  - target: object:o0
    hold_s: 1.9996233613003624
  - target: point:0.6041,-0.0740,0.0000
    hold_s: 0.28554938554900017
  - target: point:0.7197,-0.1291,0.0000
    hold_s: 0.18156374146447252
  - target: point:0.8353,-0.1842,0.0000
    hold_s: 0.3663504349917599
  - target: away
    hold_s: 2.7161338202775682
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 1.4
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.5
  - target: pictogram:o2
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o0
    hold_s: 0.6116607492740466
  - target: pictogram:o2
    hold_s: 1.0101406027069373
  - target: point:0.3787,-0.4027,0.0000
    hold_s: 0.3591771763445148
  - target: point:0.4236,-0.2206,0.0000
    hold_s: 0.2083190445808351
  - target: point:0.4686,-0.0385,0.0000
    hold_s: 0.39252617274844115
  - target: point:0.7124,0.0436,0.0824
    hold_s: 2.3964835170655707
  - target: point:0.5287,0.2894,0.0000
    hold_s: 0.1942549798419704
  - target: point:0.6380,0.1693,0.0000
    hold_s: 0.35995002669592446
  - target: point:0.7474,0.0491,0.0000
    hold_s: 0.3579723408990396
  - target: point:0.8568,-0.0710,0.0000
    hold_s: 0.33849110300282836
  - target: point:0.9662,-0.1912,0.0000
    hold_s: 0.29377263227782136
  - target: point:0.7124,-0.0881,0.0603
    hold_s: 2.2894723037804026
  - target: pictogram:o0
    hold_s: 0.3522078235760756
  - target: point:0.5741,0.4292,0.0000
    hold_s: 0.29379367828109465
  - target: point:0.7310,0.2795,0.0000
    hold_s: 0.34256119975828914
  - target: point:0.8879,0.1298,0.0000
    hold_s: 0.2787295735772073
  - target: pictogram:o0
    hold_s: 1.874803110894166
  - target: away
    hold_s: 1.678048749349328
  - target: object:o1
    hold_s: 0.7077563129226898
  - target: point:0.8863,0.4581,0.0000
    hold_s: 0.29408124880363334
  - target: point:0.8226,0.1955,0.0000
    hold_s: 0.3082964305040634
  - target: point:0.7589,-0.0671,0.0000
    hold_s: 0.3869411310866092
  - target: point:0.6952,-0.3296,0.0000
    hold_s: 0.38930596981737886
  - target: object:o1
    hold_s: 0.4994277092582672
  - target: pictogram:o2
    hold_s: 0.5345764627420924
  - target: object:o0
    hold_s: 1.1738309414869341
  - target: object:o2
    hold_s: 1.4404271082710887
  - target: point:0.7594,0.1713,0.0000
    hold_s: 0.3535041140054077
  - target: point:0.8003,0.3294,0.0000
    hold_s: 0.35922788209294415
  - target: point:0.8413,0.4874,0.0000
    hold_s: 0.3126567232879122
  - target: point:0.6042,0.4325,0.0000
    hold_s: 0.2234415027076827
  - target: point:0.5770,0.3969,0.0000
    hold_s: 0.3581434369243091
  - target: point:0.5499,0.3613,0.0000
    hold_s: 0.27027991452399186
  - target: point:0.5227,0.3257,0.0000
    hold_s: 0.24981149861063984
  - target: point:0.4955,0.2901,0.0000
    hold_s: 0.2749663540539766
  - target: point:0.4684,0.2545,0.0000
    hold_s: 0.3975348860062205
  - target: point:0.4412,0.2189,0.0000
    hold_s: 0.3440570287173824
  - target: point:0.5373,0.1722,0.0000
    hold_s: 0.391350162169305
  - target: point:0.5661,0.0424,0.0000
    hold_s: 0.3039513119933137
  - target: point:0.5949,-0.0874,0.0000
    hold_s: 0.21572279980813858
  - target: point:0.6237,-0.2172,0.0000
    hold_s: 0.2517212001338045
  - target: point:0.6525,-0.3470,0.0000
    hold_s: 0.296962723318456
  - target: point:0.8300,-0.4717,0.0000
    hold_s: 0.20814758000593397
  - target: point:0.7541,-0.4772,0.0000
    hold_s: 0.3867089894513098
  - target: point:0.6783,-0.4827,0.0000
    hold_s: 0.29071575466568245
  - target: point:0.6024,-0.4883,0.0000
    hold_s: 0.18352666347165775
  - target: point:0.5266,-0.4938,0.0000
    hold_s: 0.18938842032488745
  - target: pictogram:o0
    hold_s: 1.4081687384405426
  - target: pictogram:o2
    hold_s: 1.3724904352237008
  - target: away
    hold_s: 1.829389694007019
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 1.4
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.5
  - target: pictogram:o2
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.7124,0.0262,0.0322
    hold_s: 1.5082115449973383
  - target: point:0.7796,0.2165,0.1097
    hold_s: 2.4585569149451874
  - target: object:o2
    hold_s: 0.9055518405753669
  - target: point:0.5324,0.3371,0.0000
    hold_s: 0.18048552171738758
  - target: point:0.5665,0.2405,0.0000
    hold_s: 0.22046620413960516
  - target: point:0.6006,0.1440,0.0000
    hold_s: 0.2862864958265646
  - target: point:0.6347,0.0474,0.0000
    hold_s: 0.20550170386790959
  - target: point:0.7645,0.3845,0.0000
    hold_s: 0.19312820921180546
  - target: point:0.6133,0.0891,0.0000
    hold_s: 0.2994818235290552
  - target: point:0.4621,-0.2063,0.0000
    hold_s: 0.22071989283756366
  - target: pictogram:o2
    hold_s: 0.2526803753627177
  - target: point:0.8576,0.0161,0.0000
    hold_s: 0.37154456327579055
  - target: point:0.8253,-0.0394,0.0000
    hold_s: 0.18900436156169526
  - target: point:0.7930,-0.0949,0.0000
    hold_s: 0.18351728810154078
  - target: point:0.7606,-0.1503,0.0000
    hold_s: 0.2897762616024905
  - target: point:0.7283,-0.2058,0.0000
    hold_s: 0.22429456974821935
  - target: away
    hold_s: 2.289734361522661
  - target: pictogram:o2
    hold_s: 1.4744065380737905
  looped: false
selections: 1
