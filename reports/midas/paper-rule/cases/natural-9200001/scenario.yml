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
    hold_s: 2.0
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
  - target: point:0.5826,0.2624,0.1118
    hold_s: 1.1275222560751814
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 2.0
  - target: away
    hold_s: 1.5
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
    hold_s: 2.0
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
  - target: point:0.7405,0.0072,0.1471
    hold_s: 2.393967202814398
  - target: point:0.7405,-0.0548,0.2300
    hold_s: 0.4
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: object:o1
    hold_s: 0.22297447047712024
  - target: point:0.4776,0.3198,0.0000
    hold_s: 0.2954871686319936
  - target: point:0.4151,0.2104,0.0000
    hold_s: 0.27654160536635286
  - target: point:0.3527,0.1010,0.0000
    hold_s: 0.3915449914207322
  - target: point:0.2903,-0.0084,0.0000
    hold_s: 0.1843022777508091
  - target: pictogram:o0
    hold_s: 0.670547582108098
  - target: object:o0
    hold_s: 2.4503926095352186
  - target: away
    hold_s: 0.9829327750328846
  - target: pictogram:o4
    hold_s: 0.5863250587501003
  - target: pictogram:o4
    hold_s: 0.25486919764240235
  - target: away
    hold_s: 2.4223600159294003
  - target: point:0.4820,-0.2928,0.0000
    hold_s: 0.1952432466669674
  - target: point:0.5740,-0.0626,0.0000
    hold_s: 0.2065361939289022
  - target: point:0.6660,0.1677,0.0000
    hold_s: 0.23347566252409618
  - target: point:0.7580,0.3979,0.0000
    hold_s: 0.3493841771644965
  - target: point:0.9021,-0.3548,0.0000
    hold_s: 0.18202514665722955
  - target: point:0.6180,-0.0800,0.0000
    hold_s: 0.3647397468534825
  - target: point:0.3340,0.1948,0.0000
    hold_s: 0.3282357155847475
  - target: away
    hold_s: 2.751272677971763
  - target: away
    hold_s: 1.2865225471867332
  - target: pictogram:o4
    hold_s: 0.4454702795591604
  - target: pictogram:o3
    hold_s: 0.5597546326665309
  - target: point:0.7405,0.0244,0.0967
    hold_s: 0.6766902143628306
  - target: point:0.5984,-0.1886,0.1515
    hold_s: 0.8545061049199849
  - target: object:o2
    hold_s: 0.4867051202957469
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
  - target: pictogram:o4
    hold_s: 2.382798949508206
  - target: point:0.7706,-0.0501,0.0000
    hold_s: 0.35098509983038384
  - target: point:0.7771,-0.1421,0.0000
    hold_s: 0.3185093055684511
  - target: point:0.7837,-0.2342,0.0000
    hold_s: 0.2006994032627743
  - target: point:0.7902,-0.3262,0.0000
    hold_s: 0.2957610044249611
  - target: point:0.7967,-0.4183,0.0000
    hold_s: 0.20056816411776857
  - target: object:o0
    hold_s: 1.813815360807134
  - target: point:0.5984,-0.1152,0.2400
    hold_s: 0.4
  - target: pictogram:o0
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o0
    hold_s: 0.6529199768403694
  - target: point:0.2828,-0.4324,0.0000
    hold_s: 0.2218608415326498
  - target: point:0.3658,-0.3565,0.0000
    hold_s: 0.22493292921005026
  - target: point:0.4487,-0.2807,0.0000
    hold_s: 0.18958707312134998
  - target: point:0.5316,-0.2048,0.0000
    hold_s: 0.35936262718290635
  - target: object:o0
    hold_s: 1.8273243267897135
  - target: object:o3
    hold_s: 0.9615442580779205
  - target: point:0.8847,-0.2398,0.0000
    hold_s: 0.2672741844180446
  - target: point:0.8745,-0.3248,0.0000
    hold_s: 0.376155696624654
  - target: point:0.8642,-0.4098,0.0000
    hold_s: 0.3823726615994849
  - target: point:0.8540,-0.4948,0.0000
    hold_s: 0.340450527327266
  - target: pictogram:o4
    hold_s: 0.5133911127487101
  - target: point:0.6637,-0.1069,0.0000
    hold_s: 0.25341821822160066
  - target: point:0.6432,-0.1646,0.0000
    hold_s: 0.3004847303167967
  - target: point:0.6226,-0.2222,0.0000
    hold_s: 0.36704807119087013
  - target: point:0.6020,-0.2798,0.0000
    hold_s: 0.22095841075401634
  - target: point:0.5814,-0.3374,0.0000
    hold_s: 0.24460006948664784
  - target: point:0.5984,-0.1716,0.1561
    hold_s: 1.9441643150050185
  - target: pictogram:o3
    hold_s: 0.7364793176740604
  - target: point:0.3479,-0.3577,0.0000
    hold_s: 0.29307713143749775
  - target: point:0.3493,-0.2902,0.0000
    hold_s: 0.34231357548644215
  - target: point:0.3508,-0.2228,0.0000
    hold_s: 0.35801806318643836
  - target: point:0.3523,-0.1553,0.0000
    hold_s: 0.35978223035202483
  - target: point:0.3537,-0.0878,0.0000
    hold_s: 0.24035866984945103
  - target: point:0.3552,-0.0204,0.0000
    hold_s: 0.26110382744438776
  - target: away
    hold_s: 2.173989527866303
  - target: object:o1
    hold_s: 0.31528817956031613
  - target: point:0.5946,0.0172,0.0000
    hold_s: 0.23897005745428213
  - target: point:0.5257,-0.0559,0.0000
    hold_s: 0.2349349740901608
  - target: point:0.4567,-0.1289,0.0000
    hold_s: 0.28788037484130513
  - target: point:0.3877,-0.2020,0.0000
    hold_s: 0.3409354230922158
  - target: point:0.7512,-0.4605,0.0000
    hold_s: 0.3780678866994078
  - target: point:0.6938,-0.4112,0.0000
    hold_s: 0.3187694460061724
  - target: point:0.6364,-0.3620,0.0000
    hold_s: 0.3104808553692844
  - target: point:0.5790,-0.3127,0.0000
    hold_s: 0.23100348289448838
  - target: point:0.5216,-0.2634,0.0000
    hold_s: 0.18112330463441054
  - target: point:0.4642,-0.2141,0.0000
    hold_s: 0.396569428734758
  - target: point:0.4068,-0.1648,0.0000
    hold_s: 0.2654965744940543
  - target: point:0.5984,-0.0625,0.1549
    hold_s: 1.5952588604581102
  - target: pictogram:o4
    hold_s: 1.8981221012147107
  - target: pictogram:o3
    hold_s: 1.4666649401668954
  - target: away
    hold_s: 1.9812388793474587
  - target: point:0.9799,-0.3034,0.0000
    hold_s: 0.3094289976171407
  - target: point:0.7741,-0.2369,0.0000
    hold_s: 0.29330709238645
  - target: point:0.5683,-0.1705,0.0000
    hold_s: 0.3324868610952512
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
  - target: point:0.5826,0.1856,0.2300
    hold_s: 0.4
  - target: pictogram:o3
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: point:0.5826,0.1096,0.1045
    hold_s: 1.4410171513381564
  - target: object:o3
    hold_s: 0.40201303470365796
  - target: object:o0
    hold_s: 2.2536723374097734
  - target: pictogram:o0
    hold_s: 1.7358612146437291
  - target: pictogram:o0
    hold_s: 0.49945414044439007
  - target: pictogram:o3
    hold_s: 0.49325280313847775
  - target: pictogram:o4
    hold_s: 2.2141146738912685
  - target: point:0.5826,0.1069,0.1036
    hold_s: 0.5130613646468827
  - target: pictogram:o3
    hold_s: 0.4276286679887139
  - target: point:0.6326,0.0369,0.0000
    hold_s: 0.3027096429541658
  - target: point:0.5401,-0.0139,0.0000
    hold_s: 0.28043247738215715
  - target: point:0.4477,-0.0647,0.0000
    hold_s: 0.3876868328460883
  - target: point:0.3552,-0.1155,0.0000
    hold_s: 0.3361671196368693
  - target: point:0.2627,-0.1663,0.0000
    hold_s: 0.21266977803803308
  - target: object:o2
    hold_s: 0.640703725348936
  - target: point:0.9290,0.3150,0.0000
    hold_s: 0.2745228723648643
  - target: point:0.9020,0.0500,0.0000
    hold_s: 0.38928275777655813
  - target: point:0.8749,-0.2150,0.0000
    hold_s: 0.21613388762634028
  - target: point:0.8479,-0.4800,0.0000
    hold_s: 0.18203203473360513
  - target: pictogram:o0
    hold_s: 0.47027740751588787
  - target: object:o1
    hold_s: 0.31756205041634317
  - target: away
    hold_s: 2.6129281881012885
  - target: pictogram:o4
    hold_s: 0.802640198830012
  - target: pictogram:o3
    hold_s: 1.7373896289760562
  - target: pictogram:o3
    hold_s: 0.8684508555930186
  - target: pictogram:o0
    hold_s: 2.080560182440886
  - target: point:0.5984,-0.1934,0.1419
    hold_s: 0.7164370168352452
  - target: pictogram:o3
    hold_s: 0.5735817688218638
  - target: away
    hold_s: 1.9763160755488234
  - target: point:0.5826,0.2420,0.1115
    hold_s: 1.1468030618387322
  - target: pictogram:o0
    hold_s: 2.4616265247549785
  - target: pictogram:o4
    hold_s: 0.38451465916631367
  - target: object:o4
    hold_s: 2.073685073379509
  - target: point:0.4497,-0.3070,0.0000
    hold_s: 0.3107246093602274
  - target: point:0.4896,-0.2403,0.0000
    hold_s: 0.2802150283457605
  - target: point:0.5295,-0.1736,0.0000
    hold_s: 0.2331012364850885
  - target: point:0.5694,-0.1069,0.0000
    hold_s: 0.25743483277052664
  - target: point:0.6093,-0.0402,0.0000
    hold_s: 0.28072020600466524
  - target: point:0.7405,-0.0548,0.2300
    hold_s: 0.4
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: object:o1
    hold_s: 0.2349011058907603
  - target: point:0.5826,0.2622,0.1120
    hold_s: 0.7954535686023909
  - target: pictogram:o4
    hold_s: 1.4280424583122657
  - target: point:0.2774,0.5105,0.0000
    hold_s: 0.32250989836749716
  - target: point:0.3574,0.2091,0.0000
    hold_s: 0.23807677273073669
  - target: point:0.4375,-0.0924,0.0000
    hold_s: 0.30410729498874034
  - target: point:0.5175,-0.3938,0.0000
    hold_s: 0.3196571596499288
  - target: pictogram:o0
    hold_s: 0.3157498611885211
  - target: object:o0
    hold_s: 0.9415293569804122
  - target: object:o2
    hold_s: 0.4626392138443657
  - target: pictogram:o3
    hold_s: 0.6303938042843269
  - target: point:0.5335,0.4261,0.0000
    hold_s: 0.21174364679856686
  - target: point:0.5974,0.2426,0.0000
    hold_s: 0.3733440054570164
  - target: point:0.6613,0.0590,0.0000
    hold_s: 0.25965658819604104
  - target: point:0.7253,-0.1245,0.0000
    hold_s: 0.27612733571519354
  - target: point:0.7892,-0.3080,0.0000
    hold_s: 0.2803509649962276
  - target: point:0.8531,-0.4915,0.0000
    hold_s: 0.34897367653700895
  - target: object:o2
    hold_s: 0.21747963753795266
  - target: object:o0
    hold_s: 2.2574553529488117
  - target: point:0.7405,-0.1317,0.1338
    hold_s: 0.8303715803989669
  - target: pictogram:o3
    hold_s: 0.38284755681866567
  - target: point:0.4606,-0.1977,0.0000
    hold_s: 0.2159723759815122
  - target: point:0.4554,-0.0479,0.0000
    hold_s: 0.37250885660041866
  - target: point:0.4502,0.1018,0.0000
    hold_s: 0.22874738697585448
  - target: point:0.4449,0.2516,0.0000
    hold_s: 0.18808044952092895
  - target: point:0.4397,0.4014,0.0000
    hold_s: 0.3925986956252869
  - target: object:o0
    hold_s: 1.8602058513314401
  - target: point:0.6547,0.1559,0.0000
    hold_s: 0.23592126616239556
  - target: point:0.7167,0.2081,0.0000
    hold_s: 0.27642529510309827
  - target: point:0.7786,0.2603,0.0000
    hold_s: 0.24965304306399344
  - target: point:0.8405,0.3126,0.0000
    hold_s: 0.31068725038515144
  - target: point:0.9024,0.3648,0.0000
    hold_s: 0.34691571051481634
  - target: point:0.4190,0.3364,0.0000
    hold_s: 0.2384534008836437
  - target: point:0.4622,0.2738,0.0000
    hold_s: 0.21230632958938722
  - target: point:0.5053,0.2112,0.0000
    hold_s: 0.32713975392640804
  - target: point:0.5484,0.1486,0.0000
    hold_s: 0.20355974897758242
  - target: point:0.5916,0.0860,0.0000
    hold_s: 0.20194775031893103
  - target: point:0.6347,0.0234,0.0000
    hold_s: 0.18121342380575578
  - target: point:0.6779,-0.0392,0.0000
    hold_s: 0.24412227521363916
  - target: point:0.5826,0.2318,0.1398
    hold_s: 2.385449771207428
  - target: away
    hold_s: 2.790013742592372
  - target: pictogram:o3
    hold_s: 0.33140423255944695
  - target: point:0.8804,0.5026,0.0000
    hold_s: 0.36186622256138284
  - target: point:0.7711,0.4345,0.0000
    hold_s: 0.3589343682496494
  - target: point:0.6617,0.3665,0.0000
    hold_s: 0.24783527574938816
  - target: point:0.5524,0.2985,0.0000
    hold_s: 0.2047611892870096
  - target: point:0.4430,0.2305,0.0000
    hold_s: 0.28887886047943007
  - target: pictogram:o3
    hold_s: 1.3881764078997667
  - target: point:0.7017,0.1735,0.0000
    hold_s: 0.1965781389884178
  - target: point:0.6108,0.0452,0.0000
    hold_s: 0.21448605191226716
  - target: point:0.5199,-0.0832,0.0000
    hold_s: 0.30712482899267596
  - target: point:0.4289,-0.2115,0.0000
    hold_s: 0.35913441842555505
  - target: point:0.3380,-0.3398,0.0000
    hold_s: 0.33804107883019063
  - target: point:0.7405,-0.0548,0.2300
    hold_s: 0.4
  - target: pictogram:o4
    hold_s: 2.0
  - target: away
    hold_s: 1.5
  - target: pictogram:o3
    hold_s: 0.3740563232767481
  - target: point:0.7959,0.2878,0.0000
    hold_s: 0.28907712752092213
  - target: point:0.7557,-0.0372,0.0000
    hold_s: 0.2564372562198971
  - target: point:0.7155,-0.3622,0.0000
    hold_s: 0.2767057362983044
  - target: pictogram:o3
    hold_s: 0.6613115870618058
  - target: point:0.3440,-0.1059,0.0000
    hold_s: 0.302689047309491
  - target: point:0.3404,-0.0890,0.0000
    hold_s: 0.3724689027467484
  - target: point:0.3369,-0.0721,0.0000
    hold_s: 0.23977427584781077
  - target: point:0.3333,-0.0552,0.0000
    hold_s: 0.20701034390263096
  - target: point:0.3297,-0.0383,0.0000
    hold_s: 0.3985346622300113
  - target: point:0.3261,-0.0214,0.0000
    hold_s: 0.3387114862182704
  - target: point:0.3226,-0.0046,0.0000
    hold_s: 0.36892441650857277
  - target: object:o0
    hold_s: 1.9157429010020515
  - target: pictogram:o3
    hold_s: 0.5635619833588261
  - target: pictogram:o4
    hold_s: 0.5749646763459313
  - target: pictogram:o3
    hold_s: 1.740777642715652
  - target: point:0.3914,0.0014,0.0000
    hold_s: 0.286485479985656
  - target: point:0.5412,0.0205,0.0000
    hold_s: 0.34714727726077055
  - target: point:0.6911,0.0396,0.0000
    hold_s: 0.28423937814806033
  - target: point:0.8409,0.0587,0.0000
    hold_s: 0.18047028334209853
  - target: object:o2
    hold_s: 0.27199300814454475
  - target: point:0.5984,-0.0624,0.1133
    hold_s: 0.395662818745017
  - target: pictogram:o4
    hold_s: 2.0645359719406424
  - target: pictogram:o4
    hold_s: 0.4617878680825671
  - target: pictogram:o0
    hold_s: 0.32646884682027055
  - target: away
    hold_s: 0.5319442025769433
  - target: pictogram:o0
    hold_s: 2.138775638196435
  - target: point:0.3083,0.3810,0.0000
    hold_s: 0.2670580709507127
  - target: point:0.5286,0.1210,0.0000
    hold_s: 0.19140073959325968
  - target: point:0.7489,-0.1391,0.0000
    hold_s: 0.32837142404437114
  - target: point:0.9692,-0.3992,0.0000
    hold_s: 0.35969777524702606
  - target: point:0.8459,-0.4669,0.0000
    hold_s: 0.23606454201093915
  - target: point:0.8142,-0.4268,0.0000
    hold_s: 0.26466446172244046
  - target: point:0.7825,-0.3867,0.0000
    hold_s: 0.29324762709975494
  - target: point:0.7508,-0.3467,0.0000
    hold_s: 0.32353671745349694
  - target: point:0.7191,-0.3066,0.0000
    hold_s: 0.21896759604356167
  - target: point:0.6874,-0.2665,0.0000
    hold_s: 0.2868857133069742
  looped: false
selections: 1
