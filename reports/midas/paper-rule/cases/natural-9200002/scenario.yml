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
    hold_s: 2.0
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
  - target: away
    hold_s: 1.4787648227534786
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 2.0
  - target: away
    hold_s: 1.5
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
  - target: object:o1
    hold_s: 0.1938804647720449
  - target: pictogram:o0
    hold_s: 0.6011158004867123
  - target: away
    hold_s: 2.326316872291198
  - target: object:o1
    hold_s: 0.4893733083313286
  - target: point:0.3137,-0.3757,0.0000
    hold_s: 0.25016016894915805
  - target: point:0.4247,-0.3591,0.0000
    hold_s: 0.3605066258285907
  - target: point:0.5356,-0.3424,0.0000
    hold_s: 0.18512531425057266
  - target: pictogram:o0
    hold_s: 1.9195046096129067
  - target: away
    hold_s: 0.7173739992169005
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: object:o1
    hold_s: 0.18231498987684033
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
  - target: point:0.7841,0.0607,0.0000
    hold_s: 0.3038454606207397
  - target: point:0.7057,0.1207,0.0000
    hold_s: 0.32008608967437435
  - target: point:0.6273,0.1807,0.0000
    hold_s: 0.24547086960854717
  - target: point:0.5489,0.2408,0.0000
    hold_s: 0.3638291838181994
  - target: point:0.4704,0.3008,0.0000
    hold_s: 0.1958756857117001
  - target: point:0.3920,0.3608,0.0000
    hold_s: 0.2776723734894361
  - target: pictogram:o2
    hold_s: 2.3798586768824626
  - target: pictogram:o2
    hold_s: 0.6291446299556965
  - target: away
    hold_s: 2.580408836985982
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o0
    hold_s: 0.9969249148090542
  - target: point:0.4317,0.0734,0.0000
    hold_s: 0.2098996572448741
  - target: point:0.5100,0.1806,0.0000
    hold_s: 0.3663657033872404
  - target: point:0.5882,0.2878,0.0000
    hold_s: 0.2694782408897453
  - target: point:0.6665,0.3951,0.0000
    hold_s: 0.3544164747693899
  - target: point:0.7448,0.5023,0.0000
    hold_s: 0.2891050232308939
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
  - target: object:o1
    hold_s: 0.4577165802804286
  - target: point:0.4547,0.3326,0.0000
    hold_s: 0.22894615828530848
  - target: point:0.4311,0.3900,0.0000
    hold_s: 0.3837294601954567
  - target: point:0.4076,0.4475,0.0000
    hold_s: 0.24748090235612402
  - target: point:0.3840,0.5049,0.0000
    hold_s: 0.3325462203568696
  - target: point:0.7124,0.0185,0.0413
    hold_s: 0.5640559458371301
  - target: pictogram:o0
    hold_s: 0.3602121477914386
  - target: object:o1
    hold_s: 0.36749759739381377
  - target: pictogram:o0
    hold_s: 1.632937355537597
  - target: point:0.3074,0.1996,0.0000
    hold_s: 0.35698978775166434
  - target: point:0.3690,0.0869,0.0000
    hold_s: 0.22764988473022235
  - target: point:0.4307,-0.0258,0.0000
    hold_s: 0.28101429579586096
  - target: point:0.4923,-0.1385,0.0000
    hold_s: 0.3586430114711533
  - target: pictogram:o0
    hold_s: 0.5238184737276602
  - target: pictogram:o0
    hold_s: 0.6215604439177044
  - target: point:0.7796,0.0852,0.0962
    hold_s: 2.1150552256386708
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: away
    hold_s: 2.8137667854804027
  - target: point:0.4509,0.1719,0.0000
    hold_s: 0.3390331316517855
  - target: point:0.5694,0.0881,0.0000
    hold_s: 0.28002772596114334
  - target: point:0.6878,0.0044,0.0000
    hold_s: 0.3531831328895956
  - target: point:0.8063,-0.0794,0.0000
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
  - target: point:0.7960,-0.0277,0.0000
    hold_s: 0.3572401525209361
  - target: point:0.7248,-0.0776,0.0000
    hold_s: 0.3122949839288062
  - target: point:0.6537,-0.1275,0.0000
    hold_s: 0.2622628709250805
  - target: pictogram:o2
    hold_s: 0.5212282985260848
  - target: point:0.7796,0.2255,0.1112
    hold_s: 1.0994851789177023
  - target: away
    hold_s: 2.5925201279771906
  - target: away
    hold_s: 2.623742947765312
  - target: point:0.7796,0.1529,0.2350
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o0
    hold_s: 1.3796871413278295
  - target: point:0.8912,0.2840,0.0000
    hold_s: 0.30405367661340527
  - target: point:0.7356,0.2049,0.0000
    hold_s: 0.21625446802787263
  - target: point:0.5801,0.1257,0.0000
    hold_s: 0.30380727976637073
  - target: point:0.4246,0.0466,0.0000
    hold_s: 0.31130394340337136
  - target: point:0.2691,-0.0326,0.0000
    hold_s: 0.343962337348762
  - target: object:o2
    hold_s: 1.6266141532163876
  - target: object:o1
    hold_s: 0.4436496581707808
  - target: point:0.5614,0.4762,0.0000
    hold_s: 0.3904013298513823
  - target: point:0.6223,0.3667,0.0000
    hold_s: 0.20026794161890035
  - target: point:0.6832,0.2572,0.0000
    hold_s: 0.22779232648335487
  - target: point:0.7441,0.1477,0.0000
    hold_s: 0.3679048113152975
  - target: point:0.8049,0.0382,0.0000
    hold_s: 0.3729710986176996
  - target: point:0.8658,-0.0713,0.0000
    hold_s: 0.3310154360502662
  - target: pictogram:o2
    hold_s: 0.31500708730800686
  - target: away
    hold_s: 0.7100818875034894
  - target: point:0.5271,-0.3029,0.0000
    hold_s: 0.21913750619079056
  - target: point:0.6401,-0.3097,0.0000
    hold_s: 0.2303199080672474
  - target: point:0.7532,-0.3166,0.0000
    hold_s: 0.3965661255642827
  - target: point:0.8663,-0.3235,0.0000
    hold_s: 0.243356852961719
  - target: point:0.9794,-0.3304,0.0000
    hold_s: 0.2088840218430084
  - target: point:0.6925,-0.0766,0.0000
    hold_s: 0.22730809935680873
  - target: point:0.6998,-0.0500,0.0000
    hold_s: 0.3655858092693453
  - target: point:0.7072,-0.0234,0.0000
    hold_s: 0.25939090643944923
  - target: point:0.7145,0.0033,0.0000
    hold_s: 0.28065234692754265
  - target: point:0.7219,0.0299,0.0000
    hold_s: 0.19419768306525187
  - target: point:0.7124,0.0198,0.0698
    hold_s: 0.5798200312047643
  - target: point:0.6150,-0.0741,0.0000
    hold_s: 0.2601329644945975
  - target: point:0.5440,-0.2509,0.0000
    hold_s: 0.3173081998244055
  - target: point:0.4729,-0.4277,0.0000
    hold_s: 0.21328983786167202
  - target: pictogram:o0
    hold_s: 0.4022150765942064
  - target: pictogram:o0
    hold_s: 0.9864287767984963
  - target: point:0.4637,0.1147,0.0000
    hold_s: 0.3196416782772363
  - target: point:0.5370,-0.1134,0.0000
    hold_s: 0.2651528453364541
  - target: point:0.6102,-0.3416,0.0000
    hold_s: 0.3459314403732841
  - target: pictogram:o0
    hold_s: 0.6106094504083084
  - target: object:o2
    hold_s: 1.7704892280915927
  - target: object:o0
    hold_s: 0.8994914146141038
  - target: pictogram:o2
    hold_s: 2.4779217651798193
  - target: away
    hold_s: 1.7045760430265298
  - target: pictogram:o2
    hold_s: 0.30620345219075584
  - target: away
    hold_s: 0.9309197133013459
  - target: point:0.7124,-0.0815,0.0699
    hold_s: 0.6343231431642173
  - target: pictogram:o0
    hold_s: 0.49056980877310985
  - target: point:0.8699,0.3911,0.0000
    hold_s: 0.3035254131966526
  - target: point:0.7659,0.2441,0.0000
    hold_s: 0.27987704132636015
  - target: point:0.6620,0.0972,0.0000
    hold_s: 0.3391307296805805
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
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: object:o2
    hold_s: 2.4489630610724253
  - target: away
    hold_s: 2.7662744098499936
  - target: pictogram:o0
    hold_s: 1.5037514170021602
  - target: pictogram:o0
    hold_s: 0.7379473476493146
  - target: pictogram:o2
    hold_s: 2.416502803905909
  - target: object:o1
    hold_s: 0.21916286563241788
  - target: point:0.7873,-0.2671,0.0000
    hold_s: 0.22026879982409467
  - target: point:0.7922,-0.2217,0.0000
    hold_s: 0.3184445551572489
  - target: point:0.7971,-0.1764,0.0000
    hold_s: 0.38848919182878017
  - target: point:0.8020,-0.1310,0.0000
    hold_s: 0.3942356739026253
  - target: point:0.8069,-0.0856,0.0000
    hold_s: 0.18320506502570144
  - target: point:0.8118,-0.0403,0.0000
    hold_s: 0.20894322558522826
  - target: point:0.7845,-0.4523,0.0000
    hold_s: 0.2719271565179292
  - target: point:0.7503,-0.3775,0.0000
    hold_s: 0.20235834588934273
  - target: point:0.7160,-0.3027,0.0000
    hold_s: 0.22846552117955052
  - target: point:0.6817,-0.2278,0.0000
    hold_s: 0.3323628844573826
  - target: pictogram:o2
    hold_s: 0.6319629326924406
  - target: point:0.7796,0.2040,0.1402
    hold_s: 1.97545098865545
  - target: point:0.5917,-0.5146,0.0000
    hold_s: 0.27054074002321943
  - target: point:0.5980,-0.0411,0.0000
    hold_s: 0.38453182147729836
  - target: point:0.6042,0.4325,0.0000
    hold_s: 0.2234415027076827
  - target: point:0.3171,-0.4151,0.0000
    hold_s: 0.32853491629756726
  - target: point:0.3422,-0.4360,0.0000
    hold_s: 0.21710834779042737
  - target: point:0.3673,-0.4569,0.0000
    hold_s: 0.30110580480302096
  - target: point:0.3924,-0.4778,0.0000
    hold_s: 0.28944991558008537
  - target: point:0.4175,-0.4987,0.0000
    hold_s: 0.21211663668042552
  - target: point:0.4426,-0.5196,0.0000
    hold_s: 0.2852584585446386
  - target: away
    hold_s: 2.2614862520864416
  - target: point:0.7796,0.0960,0.0864
    hold_s: 1.4696272331845603
  - target: pictogram:o0
    hold_s: 1.5702997395845923
  - target: object:o1
    hold_s: 0.6709346932463167
  - target: away
    hold_s: 0.817327658997537
  - target: point:0.3024,0.4059,0.0000
    hold_s: 0.31581755875631895
  - target: point:0.3435,0.4187,0.0000
    hold_s: 0.2754143743983575
  - target: point:0.3846,0.4315,0.0000
    hold_s: 0.2374347060993628
  - target: point:0.4258,0.4443,0.0000
    hold_s: 0.28132010183696576
  - target: point:0.4669,0.4571,0.0000
    hold_s: 0.22437122172695145
  - target: point:0.5081,0.4700,0.0000
    hold_s: 0.397678251461665
  - target: point:0.5492,0.4828,0.0000
    hold_s: 0.36252612053811273
  - target: pictogram:o0
    hold_s: 0.37344299853546437
  - target: object:o2
    hold_s: 1.6863165261682809
  - target: point:0.7124,-0.0280,0.1700
    hold_s: 0.4
  - target: pictogram:o2
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o0
    hold_s: 0.5008652657049661
  - target: object:o0
    hold_s: 1.8077916339262583
  - target: point:0.7124,-0.0974,0.0778
    hold_s: 1.444823564520792
  - target: point:0.8058,0.2196,0.0000
    hold_s: 0.2463593888090046
  - target: point:0.6344,0.2427,0.0000
    hold_s: 0.27975056871989
  - target: point:0.4630,0.2659,0.0000
    hold_s: 0.24373548327785174
  - target: point:0.2916,0.2891,0.0000
    hold_s: 0.23396062518923583
  - target: pictogram:o0
    hold_s: 0.4050573377903145
  - target: pictogram:o2
    hold_s: 0.693997123358044
  - target: object:o2
    hold_s: 1.730821220945967
  - target: pictogram:o2
    hold_s: 0.27046445809476194
  - target: pictogram:o2
    hold_s: 0.8899310772534836
  - target: away
    hold_s: 0.6672708870342747
  - target: pictogram:o0
    hold_s: 0.7126156219546338
  - target: pictogram:o0
    hold_s: 1.624080669725992
  looped: false
selections: 1
