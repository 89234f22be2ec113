# generated from seed 9200001
name: natural-9200001
description: generated from seed 9200001
seed: 9200001
catalog: /work/main/config/tasks.yml
objects: /work/main/scenes/objects.yml
pictogram_tasks: {}
user:
  scene: user.yml
  head:
    eye:
    - -0.0018983341436934753
    - 0.16311918740390907
    - 0.520655040616325
    look_at:
    - 0.5442401948714485
    - 0.10491034027932439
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
      - 0.052070714893863515
      - 0.1330134405188389
      - 0.370331319383441
      target:
      - 0.6338211534871692
      - -0.10595073166625893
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
  - target: object:o4
    hold_s: 2.316513350062425
  - target: object:o3
    hold_s: 2.4900850675817505
  - target: object:o4
    hold_s: 0.35541196403054387
  - target: object:o0
    hold_s: 2.3399574035916104
  - target: object:o1
    hold_s: 0.2419448917239779
  - target: pictogram:o4
    hold_s: 0.548016256670384
  - target: point:0.5826,0.2612,0.0836
    hold_s: 2.2677739009993325
  - target: point:0.7558,0.4180,0.0000
    hold_s: 0.2025762567614859
  - target: point:0.6165,0.3318,0.0000
    hold_s: 0.35005939973300904
  - target: point:0.4772,0.2456,0.0000
    hold_s: 0.2782884207352762
  - target: point:0.3379,0.1594,0.0000
    hold_s: 0.3528984435244216
  - target: pictogram:o3
    hold_s: 2.2304954498478122
  - target: pictogram:o3
    hold_s: 0.4248207823021579
  - target: away
    hold_s: 2.5755773036628407
  - target: pictogram:o0
    hold_s: 0.5357386062682241
  - target: pictogram:o3
    hold_s: 1.8712182388212415
  - target: point:0.6471,-0.4478,0.0000
    hold_s: 0.20003696774452448
  - target: point:0.6170,-0.3040,0.0000
    hold_s: 0.38990058960704
  - target: point:0.5869,-0.1602,0.0000
    hold_s: 0.3554528259501887
  - target: point:0.5568,-0.0165,0.0000
    hold_s: 0.251638450464957
  - target: point:0.5268,0.1273,0.0000
    hold_s: 0.3608210360846411
  - target: point:0.4967,0.2710,0.0000
    hold_s: 0.28542351096366514
  - target: point:0.4666,0.4148,0.0000
    hold_s: 0.3593046279680818
  - target: object:o0
    hold_s: 2.1778528919979254
  - target: point:0.6766,0.3800,0.0000
    hold_s: 0.3148951298570192
  - target: point:0.7060,0.3292,0.0000
    hold_s: 0.2143966357836713
  - target: point:0.7353,0.2784,0.0000
    hold_s: 0.34241976043449995
  - target: point:0.7647,0.2276,0.0000
    hold_s: 0.30559260214807715
  - target: point:0.7940,0.1767,0.0000
    hold_s: 0.18240381465103858
  - target: point:0.8234,0.1259,0.0000
    hold_s: 0.34649159359797066
  - target: point:0.7405,-0.1149,0.1373
    hold_s: 0.367431429137124
  - target: object:o4
    hold_s: 1.6684556475168613
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: away
    hold_s: 2.297678719246441
  - target: pictogram:o0
    hold_s: 0.3062632962627274
  - target: point:0.7941,-0.0382,0.0000
    hold_s: 0.18642738685297092
  - target: point:0.8464,-0.2775,0.0000
    hold_s: 0.2705219062137897
  - target: point:0.8987,-0.5169,0.0000
    hold_s: 0.2791393648154878
  - target: pictogram:o4
    hold_s: 0.26409295655435305
  - target: pictogram:o4
    hold_s: 0.4979681739556281
  - target: pictogram:o4
    hold_s: 1.3828938854986303
  - target: pictogram:o4
    hold_s: 0.9996462031645479
  - target: pictogram:o3
    hold_s: 0.6222413858935167
  - target: pictogram:o0
    hold_s: 0.5039774980312118
  - target: away
    hold_s: 2.5735474382015733
  - target: point:0.7405,0.0072,0.1017
    hold_s: 1.2121468802025817
  - target: point:0.8416,0.4996,0.0000
    hold_s: 0.29477480877214457
  - target: point:0.7335,0.3949,0.0000
    hold_s: 0.24877723988611122
  - target: point:0.6255,0.2901,0.0000
    hold_s: 0.3039571559258768
  - target: point:0.5174,0.1854,0.0000
    hold_s: 0.38004804740881426
  - target: point:0.4094,0.0806,0.0000
    hold_s: 0.2217378256814413
  - target: point:0.3013,-0.0241,0.0000
    hold_s: 0.24785069222133033
  - target: object:o1
    hold_s: 0.5184601648487119
  - target: away
    hold_s: 2.8974339552005683
  - target: away
    hold_s: 2.5966730731383323
  - target: pictogram:o4
    hold_s: 0.40942257792539005
  - target: point:0.5503,-0.4712,0.0000
    hold_s: 0.2502462988280234
  - target: point:0.5041,-0.3636,0.0000
    hold_s: 0.20043407081040315
  - target: point:0.4579,-0.2561,0.0000
    hold_s: 0.34183690603672695
  - target: object:o2
    hold_s: 0.2390643495213575
  - target: object:o1
    hold_s: 0.25041954940358746
  - target: point:0.4054,-0.4359,0.0000
    hold_s: 0.3829183376176567
  - target: point:0.6382,-0.1336,0.0000
    hold_s: 0.36743657133129
  - target: point:0.8711,0.1686,0.0000
    hold_s: 0.3765965971391456
  - target: pictogram:o0
    hold_s: 0.685966869677592
  - target: pictogram:o0
    hold_s: 0.4556519807775483
  - target: pictogram:o3
    hold_s: 0.5817546890048121
  - target: object:o0
    hold_s: 1.8130878930508096
  - target: point:0.5984,-0.1800,0.1287
    hold_s: 0.40814331104855806
  - target: object:o4
    hold_s: 2.0035719869007704
  - target: pictogram:o4
    hold_s: 0.46757383500419136
  - target: pictogram:o0
    hold_s: 0.5658044601013089
  - target: point:0.3544,-0.4550,0.0000
    hold_s: 0.34271402838719245
  - target: point:0.4254,-0.4330,0.0000
    hold_s: 0.2482602118463511
  - target: point:0.4965,-0.4110,0.0000
    hold_s: 0.2707328384580363
  - target: point:0.5675,-0.3889,0.0000
    hold_s: 0.3218012165598335
  - target: point:0.6386,-0.3669,0.0000
    hold_s: 0.33878556654815584
  - target: point:0.8074,-0.1545,0.0000
    hold_s: 0.31051156014533365
  - target: point:0.7126,-0.0708,0.0000
    hold_s: 0.3395029910189567
  - target: point:0.6178,0.0128,0.0000
    hold_s: 0.3192534360812602
  - target: point:0.5230,0.0965,0.0000
    hold_s: 0.24745747864436085
  - target: point:0.7405,-0.0548,0.2300
    hold_s: 0.4
  - target: pictogram:o4
    hold_s: 1.4
  - target: point:0.7405,-0.0548,0.2300
    hold_s: 0.5
  - target: pictogram:o4
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.5984,-0.0701,0.1235
    hold_s: 1.9370366267304429
  - target: pictogram:o0
    hold_s: 0.6927813477266975
  - target: object:o1
    hold_s: 0.738047230234786
  - target: object:o2
    hold_s: 0.19779084639073954
  - target: point:0.3366,-0.2834,0.0000
    hold_s: 0.25384899848524545
  - target: point:0.4358,-0.2609,0.0000
    hold_s: 0.37754087364987166
  - target: point:0.5350,-0.2383,0.0000
    hold_s: 0.32281610088795637
  - target: point:0.6342,-0.2158,0.0000
    hold_s: 0.18273896841607828
  - target: point:0.7334,-0.1933,0.0000
    hold_s: 0.28915510887393137
  - target: point:0.8327,-0.1707,0.0000
    hold_s: 0.23094342654268826
  - target: point:0.9319,-0.1482,0.0000
    hold_s: 0.3069534673953065
  - target: pictogram:o4
    hold_s: 0.4532655366828381
  - target: object:o2
    hold_s: 0.15
  - target: pictogram:o4
    hold_s: 0.5497298114841043
  - target: pictogram:o0
    hold_s: 1.042694729577986
  - target: object:o1
    hold_s: 0.25472696424959934
  - target: away
    hold_s: 1.1995388293036249
  - target: point:0.7405,-0.1261,0.1130
    hold_s: 1.3162010189268787
  - target: pictogram:o3
    hold_s: 0.6539995766543889
  - target: point:0.5826,0.2520,0.1149
    hold_s: 0.8867983788100235
  - target: pictogram:o4
    hold_s: 0.32724379487678
  - target: point:0.7210,0.0038,0.0000
    hold_s: 0.31971559411006567
  - target: point:0.7342,0.0303,0.0000
    hold_s: 0.295450084243925
  - target: point:0.7475,0.0568,0.0000
    hold_s: 0.39600776748461286
  - target: point:0.7607,0.0834,0.0000
    hold_s: 0.39615022751817
  - target: point:0.7739,0.1099,0.0000
    hold_s: 0.29404975866618605
  - target: point:0.7872,0.1364,0.0000
    hold_s: 0.3347325170133453
  - target: point:0.8004,0.1630,0.0000
    hold_s: 0.322501891960136
  - target: point:0.6945,-0.2888,0.0000
    hold_s: 0.21539343819824167
  - target: point:0.6478,-0.2371,0.0000
    hold_s: 0.295639354776757
  - target: point:0.6010,-0.1854,0.0000
    hold_s: 0.32210597349994863
  - target: point:0.5543,-0.1337,0.0000
    hold_s: 0.34040748130513965
  - target: point:0.5076,-0.0820,0.0000
    hold_s: 0.22118232059692583
  - target: point:0.4608,-0.0302,0.0000
    hold_s: 0.1832836336941841
  - target: point:0.4141,0.0215,0.0000
    hold_s: 0.20030360316934312
  - target: pictogram:o3
    hold_s: 1.8954832791991376
  - target: point:0.5826,0.1095,0.0815
    hold_s: 1.2353222307609684
  - target: point:0.8908,0.2465,0.0000
    hold_s: 0.3195009189592141
  - target: point:0.6365,0.3548,0.0000
    hold_s: 0.22833848644780103
  - target: point:0.3822,0.4631,0.0000
    hold_s: 0.33894629227861106
  - target: pictogram:o4
    hold_s: 0.36223598239774446
  - target: away
    hold_s: 1.410666223153001
  - target: point:0.7405,-0.1068,0.0935
    hold_s: 0.4526014609716378
  - target: pictogram:o3
    hold_s: 0.4871696986634156
  - target: pictogram:o3
    hold_s: 0.5580513470752184
  - target: away
    hold_s: 2.585894904628204
  - target: point:0.5506,0.1134,0.0000
    hold_s: 0.2525562936495461
  - target: point:0.5414,0.1111,0.0000
    hold_s: 0.3018114037752156
  - target: point:0.5322,0.1089,0.0000
    hold_s: 0.3817902030907506
  - target: point:0.5229,0.1067,0.0000
    hold_s: 0.3747359092176333
  - target: away
    hold_s: 1.2285452980430738
  - target: object:o3
    hold_s: 1.7062540848760805
  - target: away
    hold_s: 1.9544258591043469
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.8557,0.3775,0.0000
    hold_s: 0.36734189692783625
  - target: point:0.7581,0.2310,0.0000
    hold_s: 0.2437156956278495
  - target: point:0.6605,0.0845,0.0000
    hold_s: 0.2176719016115128
  - target: point:0.5630,-0.0620,0.0000
    hold_s: 0.30555389317090675
  - target: away
    hold_s: 1.6144510595336832
  - target: object:o0
    hold_s: 0.5785508825788181
  - target: pictogram:o3
    hold_s: 0.5277034706585657
  - target: point:0.7405,-0.1278,0.0854
    hold_s: 1.094976098254737
  - target: pictogram:o3
    hold_s: 0.43536138826253856
  - target: object:o1
    hold_s: 0.20323741254998043
  - target: object:o1
    hold_s: 0.5922764275208826
  - target: object:o3
    hold_s: 2.4358849815428156
  - target: object:o1
    hold_s: 0.24238715647897718
  - target: point:0.8861,-0.0092,0.0000
    hold_s: 0.34848704090487403
  - target: point:0.8992,-0.0342,0.0000
    hold_s: 0.33999148971594734
  - target: point:0.9123,-0.0591,0.0000
    hold_s: 0.3927967147144345
  - target: point:0.9254,-0.0841,0.0000
    hold_s: 0.30945290174913254
  - target: point:0.9385,-0.1091,0.0000
    hold_s: 0.26347927378266056
  - target: point:0.9516,-0.1340,0.0000
    hold_s: 0.3761103095358044
  - target: point:0.9647,-0.1590,0.0000
    hold_s: 0.3199108165655666
  - target: point:0.7405,0.0191,0.1440
    hold_s: 0.8794581859052395
  - target: point:0.9493,0.1170,0.0000
    hold_s: 0.2920611778363145
  - target: point:0.7923,0.0323,0.0000
    hold_s: 0.2925768901981631
  - target: point:0.6353,-0.0523,0.0000
    hold_s: 0.37820070809509176
  - target: point:0.4783,-0.1370,0.0000
    hold_s: 0.23561776167553147
  - target: point:0.3213,-0.2217,0.0000
    hold_s: 0.18803223477836772
  - target: pictogram:o3
    hold_s: 1.7924578801324837
  - target: pictogram:o0
    hold_s: 0.4564471243537863
  - target: pictogram:o4
    hold_s: 0.5062947039862448
  - target: object:o0
    hold_s: 1.253755113457018
  - target: pictogram:o0
    hold_s: 0.6209964601747823
  - target: object:o4
    hold_s: 1.6068358394271707
  - target: point:0.7126,-0.0321,0.0000
    hold_s: 0.3012891927306959
  - target: point:0.7557,-0.0699,0.0000
    hold_s: 0.3400573758889962
  - target: point:0.7989,-0.1077,0.0000
    hold_s: 0.3837868753062229
  - target: point:0.8420,-0.1455,0.0000
    hold_s: 0.27670910514938435
  - target: point:0.8851,-0.1833,0.0000
    hold_s: 0.33125823901004214
  - target: point:0.4531,-0.4643,0.0000
    hold_s: 0.39820334712761657
  - target: point:0.4442,-0.4465,0.0000
    hold_s: 0.247604163253001
  - target: point:0.4353,-0.4288,0.0000
    hold_s: 0.2749176313875091
  - target: point:0.4264,-0.4110,0.0000
    hold_s: 0.2505926352027919
  - target: point:0.4175,-0.3933,0.0000
    hold_s: 0.29558522351122374
  - target: object:o1
    hold_s: 0.3458331270119755
  - target: away
    hold_s: 1.7037077272853458
  - target: object:o2
    hold_s: 1.2044553690859183
  - target: point:0.7405,-0.0056,0.1128
    hold_s: 1.0658264895609264
  - target: point:0.5285,0.2100,0.0000
    hold_s: 0.2052289554383441
  - target: point:0.4748,0.2409,0.0000
    hold_s: 0.31159613842061673
  - target: point:0.4211,0.2718,0.0000
    hold_s: 0.2406079784891205
  - target: point:0.3675,0.3027,0.0000
    hold_s: 0.1870634177960799
  - target: point:0.3138,0.3335,0.0000
    hold_s: 0.36195971545376515
  - target: point:0.2601,0.3644,0.0000
    hold_s: 0.21745407021338797
  - target: pictogram:o0
    hold_s: 0.28214408969818405
  - target: pictogram:o0
    hold_s: 0.39538067690285794
  - target: away
    hold_s: 2.754941111862206
  - target: object:o3
    hold_s: 0.8830518780412926
  - target: away
    hold_s: 1.6305039367741672
  - target: point:0.5826,0.1856,0.2300
    hold_s: 0.4
  - target: pictogram:o3
    hold_s: 1.4
  - target: point:0.5826,0.1856,0.2300
    hold_s: 0.5
  - target: pictogram:o3
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: away
    hold_s: 1.0973226502918392
  - target: point:0.9500,-0.1522,0.0000
    hold_s: 0.2234129693988969
  - target: point:0.7785,-0.2469,0.0000
    hold_s: 0.340967906465549
  - target: point:0.6069,-0.3415,0.0000
    hold_s: 0.37847644431174327
  - target: object:o4
    hold_s: 0.3924856447292174
  - target: pictogram:o3
    hold_s: 1.2654160536635286
  - target: away
    hold_s: 2.111827534635282
  - target: pictogram:o0
    hold_s: 1.4195048818016447
  - target: point:0.7405,-0.0020,0.1098
    hold_s: 2.4747323460761437
  - target: object:o4
    hold_s: 1.308931035954304
  - target: point:0.7405,-0.1106,0.0953
    hold_s: 2.4617645975506326
  - target: point:0.4768,-0.4479,0.0000
    hold_s: 0.36963965991264774
  - target: point:0.4335,-0.3877,0.0000
    hold_s: 0.37784953715691705
  - target: point:0.3902,-0.3275,0.0000
    hold_s: 0.37619867343296176
  - target: point:0.3468,-0.2672,0.0000
    hold_s: 0.21493601724975225
  - target: pictogram:o4
    hold_s: 0.46452827516757556
  - target: pictogram:o4
    hold_s: 1.456482304923096
  - target: pictogram:o4
    hold_s: 0.49366573375653544
  - target: pictogram:o4
    hold_s: 2.1053849233301563
  - target: point:0.9298,0.0170,0.0000
    hold_s: 0.34782324191783376
  - target: point:0.8269,0.0528,0.0000
    hold_s: 0.21766902143628306
  - target: point:0.7241,0.0885,0.0000
    hold_s: 0.311830194693125
  - target: point:0.6213,0.1243,0.0000
    hold_s: 0.20266696381976246
  - target: away
    hold_s: 0.533060611602968
  - target: point:0.7405,-0.0055,0.0931
    hold_s: 1.7715919200225048
  - target: pictogram:o4
    hold_s: 1.8684335426385639
  - target: object:o4
    hold_s: 0.37615292279995427
  - target: point:0.8766,-0.3565,0.0000
    hold_s: 0.2197307639648094
  - target: point:0.8474,-0.2463,0.0000
    hold_s: 0.23610926912777297
  - target: point:0.8181,-0.1362,0.0000
    hold_s: 0.3475829928458617
  - target: point:0.7889,-0.0260,0.0000
    hold_s: 0.32292899831481553
  - target: point:0.7597,0.0841,0.0000
    hold_s: 0.3339432546519463
  - target: point:0.7305,0.1943,0.0000
    hold_s: 0.37761305822838365
  - target: point:0.7012,0.3044,0.0000
    hold_s: 0.39743215952032174
  - target: away
    hold_s: 1.8939957745794902
  - target: pictogram:o4
    hold_s: 0.4101104137083049
  - target: pictogram:o3
    hold_s: 0.3898010002182685
  - target: pictogram:o0
    hold_s: 1.1172061616383258
  - target: pictogram:o3
    hold_s: 2.1612513386843593
  - target: point:0.7405,-0.0548,0.2300
    hold_s: 0.4
  - target: pictogram:o4
    hold_s: 1.4
  - target: point:0.7405,-0.0548,0.2300
    hold_s: 0.5
  - target: pictogram:o4
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: away
    hold_s: 1.7660638659820216
  - target: point:0.6841,-0.4882,0.0000
    hold_s: 0.3003315854721026
  - target: point:0.6816,-0.2294,0.0000
    hold_s: 0.35731941900697983
  - target: point:0.6791,0.0295,0.0000
    hold_s: 0.18457693132007516
  - target: point:0.6766,0.2883,0.0000
    hold_s: 0.2674455187750441
  - target: pictogram:o3
    hold_s: 1.971240598129531
  - target: pictogram:o4
    hold_s: 0.8065646151610513
  - target: object:o4
    hold_s: 0.8217152460880688
  - target: pictogram:o3
    hold_s: 2.0561439951847547
  - target: pictogram:o0
    hold_s: 0.6722034102160344
  - target: pictogram:o0
    hold_s: 0.39587073121349975
  - target: point:0.3936,0.2020,0.0000
    hold_s: 0.24615442580779204
  - target: point:0.4052,0.1028,0.0000
    hold_s: 0.260632519716595
  - target: point:0.4168,0.0037,0.0000
    hold_s: 0.3242408075481333
  - target: point:0.4285,-0.0955,0.0000
    hold_s: 0.3196102250957215
  - target: point:0.4401,-0.1947,0.0000
    hold_s: 0.3361903511059642
  - target: point:0.4517,-0.2938,0.0000
    hold_s: 0.22009474324976774
  - target: away
    hold_s: 2.061333966901927
  - target: point:0.9223,0.2385,0.0000
    hold_s: 0.32545863066867053
  - target: point:0.6117,0.1223,0.0000
    hold_s: 0.2833926798275802
  - target: point:0.3011,0.0060,0.0000
    hold_s: 0.352384032733591
  - target: object:o2
    hold_s: 0.32039545906960104
  - target: object:o4
    hold_s: 0.7466675456158922
  - target: object:o0
    hold_s: 0.8088559042233532
  - target: object:o4
    hold_s: 2.0049004225733316
  - target: away
    hold_s: 1.8650096066340005
  - target: away
    hold_s: 1.353113879496607
  - target: pictogram:o0
    hold_s: 0.8214871770104741
  - target: object:o2
    hold_s: 0.355660989187803
  - target: point:0.4036,-0.0782,0.0000
    hold_s: 0.23349830276777755
  - target: point:0.4419,-0.1286,0.0000
    hold_s: 0.33095047023848323
  - target: point:0.4802,-0.1789,0.0000
    hold_s: 0.2944572172220568
  - target: point:0.5185,-0.2292,0.0000
    hold_s: 0.3233623322614856
  - target: point:0.5568,-0.2796,0.0000
    hold_s: 0.2258087310530283
  - target: point:0.5950,-0.3299,0.0000
    hold_s: 0.36294383056022783
  - target: point:0.6333,-0.3803,0.0000
    hold_s: 0.28224625051290164
  - target: pictogram:o3
    hold_s: 0.27906848957964514
  - target: object:o4
    hold_s: 1.5384810314024102
  - target: point:0.8121,-0.3679,0.0000
    hold_s: 0.25513867801078405
  - target: point:0.7669,-0.2514,0.0000
    hold_s: 0.36178970822634493
  - target: point:0.7217,-0.1349,0.0000
    hold_s: 0.2805483959005372
  - target: point:0.6765,-0.0184,0.0000
    hold_s: 0.2051824192001413
  - target: object:o1
    hold_s: 0.6192524241261639
  - target: pictogram:o3
    hold_s: 0.8378403172353712
  - target: pictogram:o3
    hold_s: 0.5723391319129733
  - target: pictogram:o3
    hold_s: 0.9184878656833464
  - target: pictogram:o0
    hold_s: 0.3709054099081329
  - target: pictogram:o0
    hold_s: 0.5242300106281576
  - target: pictogram:o4
    hold_s: 0.43481277610283164
  - target: away
    hold_s: 0.5599740481045659
  - target: pictogram:o0
    hold_s: 1.242034842531402
  - target: point:0.5826,0.1856,0.2300
    hold_s: 0.4
  - target: pictogram:o3
    hold_s: 1.4
  - target: point:0.5826,0.1856,0.2300
    hold_s: 0.5
  - target: pictogram:o3
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: object:o2
    hold_s: 0.5599156463116105
  - target: pictogram:o4
    hold_s: 0.9187379821019661
  - target: point:0.6172,-0.2475,0.0000
    hold_s: 0.24527243110927432
  - target: point:0.5539,-0.1205,0.0000
    hold_s: 0.1853585087933547
  - target: point:0.4906,0.0065,0.0000
    hold_s: 0.1905706450749035
  - target: point:0.4274,0.1336,0.0000
    hold_s: 0.2592290327220737
  - target: point:0.3641,0.2606,0.0000
    hold_s: 0.35960895583747243
  - target: point:0.3008,0.3876,0.0000
    hold_s: 0.3306308656072608
  - target: object:o2
    hold_s: 0.37361237700343797
  - target: point:0.5826,0.1390,0.1014
    hold_s: 2.352348731301484
  - target: away
    hold_s: 1.113601624686202
  - target: pictogram:o3
    hold_s: 2.3112819651313594
  - target: point:0.6304,0.4780,0.0000
    hold_s: 0.2749946122146938
  - target: point:0.6421,0.2405,0.0000
    hold_s: 0.18000748985331935
  - target: point:0.6538,0.0031,0.0000
    hold_s: 0.37536723374097736
  - target: point:0.6655,-0.2343,0.0000
    hold_s: 0.24107339329832922
  - target: point:0.6772,-0.4718,0.0000
    hold_s: 0.21152716109235842
  - target: point:0.3670,0.2649,0.0000
    hold_s: 0.25756445140275896
  - target: point:0.4647,0.2319,0.0000
    hold_s: 0.3729458989406522
  - target: point:0.5624,0.1988,0.0000
    hold_s: 0.3714114673891269
  - target: point:0.6601,0.1657,0.0000
    hold_s: 0.2339179151969997
  - target: pictogram:o0
    hold_s: 1.5192743786237088
  - target: point:0.9103,-0.3736,0.0000
    hold_s: 0.2841213831174401
  - target: point:0.7349,-0.2621,0.0000
    hold_s: 0.2938474892994576
  - target: point:0.5595,-0.1505,0.0000
    hold_s: 0.2978104116337984
  - target: pictogram:o3
    hold_s: 1.5423376269983764
  - target: object:o1
    hold_s: 0.9876997032686192
  - target: point:0.6716,-0.3157,0.0000
    hold_s: 0.2232852091631099
  - target: point:0.6440,-0.1568,0.0000
    hold_s: 0.33315736939302176
  - target: point:0.6164,0.0020,0.0000
    hold_s: 0.22326351893987428
  - target: point:0.5888,0.1609,0.0000
    hold_s: 0.3075758061743432
  - target: point:0.5613,0.3198,0.0000
    hold_s: 0.25126433097023304
  - target: point:0.5337,0.4786,0.0000
    hold_s: 0.2745228723648643
  - target: away
    hold_s: 2.588375778549126
  - target: point:0.7329,0.1949,0.0000
    hold_s: 0.38820111105126165
  - target: point:0.6298,0.2619,0.0000
    hold_s: 0.23851761430092108
  - target: point:0.5266,0.3289,0.0000
    hold_s: 0.3269516188901029
  - target: point:0.4235,0.3959,0.0000
    hold_s: 0.35348154535876786
  - target: point:0.5984,-0.0390,0.1075
    hold_s: 1.6138366325618771
  - target: object:o3
    hold_s: 1.7463125886350312
  - target: pictogram:o3
    hold_s: 0.48075304937115015
  - target: point:0.5826,0.1856,0.2300
    hold_s: 0.4
  - target: pictogram:o3
    hold_s: 1.4
  - target: point:0.5826,0.1856,0.2300
    hold_s: 0.5
  - target: pictogram:o3
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: point:0.6498,-0.3907,0.0000
    hold_s: 0.23538780112861932
  - target: point:0.6989,-0.3972,0.0000
    hold_s: 0.37500210003127515
  - target: point:0.7479,-0.4038,0.0000
    hold_s: 0.22447502142858694
  - target: point:0.7970,-0.4104,0.0000
    hold_s: 0.2933698483791792
  - target: point:0.8461,-0.4169,0.0000
    hold_s: 0.2808820238771035
  - target: point:0.8952,-0.4235,0.0000
    hold_s: 0.29943077556132347
  - target: point:0.4527,-0.3396,0.0000
    hold_s: 0.3887926679181978
  - target: point:0.5877,-0.3065,0.0000
    hold_s: 0.3573685073379509
  - target: point:0.7226,-0.2733,0.0000
    hold_s: 0.22009635520671106
  - target: point:0.8576,-0.2402,0.0000
    hold_s: 0.34544272276819055
  - target: object:o2
    hold_s: 1.3974204438827447
  - target: object:o1
    hold_s: 0.42448687729504175
  - target: pictogram:o0
    hold_s: 0.5241844352848559
  - target: pictogram:o3
    hold_s: 0.7631621383587195
  - target: pictogram:o3
    hold_s: 1.0411510677222984
  - target: object:o3
    hold_s: 1.2851150628714667
  - target: object:o1
    hold_s: 0.5300657097153273
  - target: pictogram:o0
    hold_s: 0.6942337143707942
  - target: pictogram:o4
    hold_s: 0.6131478708462587
  - target: pictogram:o4
    hold_s: 1.5681480911979406
  - target: pictogram:o0
    hold_s: 1.946840403720375
  - target: pictogram:o0
    hold_s: 0.5320620340653189
  - target: object:o1
    hold_s: 0.1700303877304867
  - target: pictogram:o0
    hold_s: 0.6260865549784793
  - target: object:o2
    hold_s: 0.21373561520561457
  - target: pictogram:o4
    hold_s: 1.3443176147371232
  - target: pictogram:o4
    hold_s: 1.9562558141618995
  - target: pictogram:o3
    hold_s: 2.301336490079018
  - target: point:0.7235,-0.3699,0.0000
    hold_s: 0.3008382266797422
  - target: point:0.7517,-0.3322,0.0000
    hold_s: 0.3113359399699492
  - target: point:0.7799,-0.2944,0.0000
    hold_s: 0.2571365152227165
  - target: point:0.8081,-0.2567,0.0000
    hold_s: 0.2419281058733623
  - target: point:0.8363,-0.2189,0.0000
    hold_s: 0.19590087753798516
  - target: point:0.8645,-0.1812,0.0000
    hold_s: 0.18134060606683092
  - target: point:0.8928,-0.1434,0.0000
    hold_s: 0.2021565431845565
  - target: away
    hold_s: 2.9048899140072915
  - target: point:0.6475,-0.2591,0.0000
    hold_s: 0.2886120760092251
  - target: point:0.6529,-0.2589,0.0000
    hold_s: 0.35145533113503763
  - target: point:0.6584,-0.2588,0.0000
    hold_s: 0.3228518811376888
  - target: point:0.6639,-0.2586,0.0000
    hold_s: 0.39310636935465515
  - target: point:0.6693,-0.2584,0.0000
    hold_s: 0.24129786908178713
  - target: point:0.6748,-0.2583,0.0000
    hold_s: 0.24817778262463303
  - target: object:o4
    hold_s: 1.3616697806280857
  - target: away
    hold_s: 0.5107225030604993
  - target: pictogram:o4
    hold_s: 0.42809230048111235
  - target: point:0.7405,-0.1193,0.0931
    hold_s: 0.7058470435376658
  - target: point:0.3202,-0.0711,0.0000
    hold_s: 0.34691571051481634
  - target: point:0.3434,-0.1734,0.0000
    hold_s: 0.3515602726487883
  - target: point:0.3666,-0.2757,0.0000
    hold_s: 0.22778798023076
  - target: point:0.3898,-0.3780,0.0000
    hold_s: 0.2020692797630544
  - target: point:0.4129,-0.4803,0.0000
    hold_s: 0.28422747704693097
  - target: pictogram:o3
    hold_s: 0.8522725393960551
  - target: object:o0
    hold_s: 1.7713975392640804
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 1.4
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.5
  - target: pictogram:o0
    hold_s: 1.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o0
    hold_s: 1.0791733717612406
  - target: object:o4
    hold_s: 1.4543033662010085
  - target: pictogram:o3
    hold_s: 0.8850572315230181
  - target: point:0.7405,0.0178,0.0829
    hold_s: 1.830266653472166
  - target: pictogram:o4
    hold_s: 0.8592235141781845
  - target: point:0.8552,0.3259,0.0000
    hold_s: 0.2408928025208597
  - target: point:0.7619,0.1437,0.0000
    hold_s: 0.31761740734807464
  - target: point:0.6686,-0.0385,0.0000
    hold_s: 0.2888176407899766
  - target: point:0.5753,-0.2207,0.0000
    hold_s: 0.34641251985563526
  - target: point:0.4820,-0.4029,0.0000
    hold_s: 0.3823048360108813
  - target: point:0.3380,-0.3398,0.0000
    hold_s: 0.30712482899267596
  - target: point:0.5670,-0.0722,0.0000
    hold_s: 0.35913441842555505
  - target: point:0.7961,0.1955,0.0000
    hold_s: 0.33804107883019063
  looped: false
selections: 1
