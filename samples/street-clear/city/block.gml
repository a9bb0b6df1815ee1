<?xml version="1.0" encoding="UTF-8"?>
<core:CityModel xmlns:core="http://www.opengis.net/citygml/2.0" xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gml="http://www.opengis.net/gml">
  <gml:name>skydome synthetic LoD2 model</gml:name>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_000">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_000_s0">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657659.8527 6860569.1029 35.0004 657664.7058 6860582.1398 35.0003 657677.1074 6860577.5233 35.0003 657672.2543 6860564.4863 35.0004 657659.8527 6860569.1029 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_000_s1">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657659.8527 6860569.1029 35.0004 657672.2543 6860564.4863 35.0004 657672.2545 6860564.4867 74.1257 657666.0538 6860566.7950 78.2501 657659.8530 6860569.1033 74.1258 657659.8527 6860569.1029 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_000_s2">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657672.2543 6860564.4863 35.0004 657677.1074 6860577.5233 35.0003 657677.1075 6860577.5236 74.1256 657672.2545 6860564.4867 74.1257 657672.2543 6860564.4863 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_000_s3">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657677.1074 6860577.5233 35.0003 657664.7058 6860582.1398 35.0003 657664.7061 6860582.1401 74.1256 657670.9068 6860579.8319 78.2500 657677.1075 6860577.5236 74.1256 657677.1074 6860577.5233 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_000_s4">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657664.7058 6860582.1398 35.0003 657659.8527 6860569.1029 35.0004 657659.8530 6860569.1033 74.1258 657664.7061 6860582.1401 74.1256 657664.7058 6860582.1398 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_000_s5">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657659.8530 6860569.1033 74.1258 657666.0538 6860566.7950 78.2501 657670.9068 6860579.8319 78.2500 657664.7061 6860582.1401 74.1256 657659.8530 6860569.1033 74.1258</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_000_s6">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657672.2545 6860564.4867 74.1257 657677.1075 6860577.5236 74.1256 657670.9068 6860579.8319 78.2500 657666.0538 6860566.7950 78.2501 657672.2545 6860564.4867 74.1257</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_001">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_001_s7">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657664.9627 6860582.0442 35.0003 657668.2924 6860590.9888 35.0002 657680.4371 6860586.4679 35.0002 657677.1074 6860577.5233 35.0003 657664.9627 6860582.0442 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_001_s8">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657664.9627 6860582.0442 35.0003 657677.1074 6860577.5233 35.0003 657677.1075 6860577.5234 51.9972 657671.0352 6860579.7839 56.2664 657664.9628 6860582.0443 51.9973 657664.9627 6860582.0442 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_001_s9">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657677.1074 6860577.5233 35.0003 657680.4371 6860586.4679 35.0002 657680.4371 6860586.4680 51.9971 657677.1075 6860577.5234 51.9972 657677.1074 6860577.5233 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_001_s10">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657680.4371 6860586.4679 35.0002 657668.2924 6860590.9888 35.0002 657668.2925 6860590.9889 51.9972 657674.3649 6860588.7285 56.2664 657680.4371 6860586.4680 51.9971 657680.4371 6860586.4679 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_001_s11">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657668.2924 6860590.9888 35.0002 657664.9627 6860582.0442 35.0003 657664.9628 6860582.0443 51.9973 657668.2925 6860590.9889 51.9972 657668.2924 6860590.9888 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_001_s12">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657664.9628 6860582.0443 51.9973 657671.0352 6860579.7839 56.2664 657674.3649 6860588.7285 56.2664 657668.2925 6860590.9889 51.9972 657664.9628 6860582.0443 51.9973</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_001_s13">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657677.1075 6860577.5234 51.9972 657680.4371 6860586.4680 51.9971 657674.3649 6860588.7285 56.2664 657671.0352 6860579.7839 56.2664 657677.1075 6860577.5234 51.9972</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_002">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_002_s14">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657668.7071 6860590.8345 35.0002 657673.4132 6860603.4767 35.0001 657685.1433 6860599.1101 35.0001 657680.4371 6860586.4679 35.0002 657668.7071 6860590.8345 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_002_s15">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657668.7071 6860590.8345 35.0002 657680.4371 6860586.4679 35.0002 657680.4372 6860586.4680 60.4242 657668.7072 6860590.8346 60.4243 657668.7071 6860590.8345 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_002_s16">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657680.4371 6860586.4679 35.0002 657685.1433 6860599.1101 35.0001 657685.1433 6860599.1102 60.4242 657680.4372 6860586.4680 60.4242 657680.4371 6860586.4679 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_002_s17">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657685.1433 6860599.1101 35.0001 657673.4132 6860603.4767 35.0001 657673.4134 6860603.4768 60.4242 657685.1433 6860599.1102 60.4242 657685.1433 6860599.1101 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_002_s18">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657673.4132 6860603.4767 35.0001 657668.7071 6860590.8345 35.0002 657668.7072 6860590.8346 60.4243 657673.4134 6860603.4768 60.4242 657673.4132 6860603.4767 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_002_s19">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657668.7072 6860590.8346 60.4243 657680.4372 6860586.4680 60.4242 657685.1433 6860599.1102 60.4242 657673.4134 6860603.4768 60.4242 657668.7072 6860590.8346 60.4243</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_003">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_003_s20">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657668.9037 6860605.1555 35.0001 657672.3489 6860614.4106 35.0001 657686.5962 6860609.1069 35.0001 657683.1509 6860599.8518 35.0001 657668.9037 6860605.1555 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_003_s21">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657668.9037 6860605.1555 35.0001 657683.1509 6860599.8518 35.0001 657683.1510 6860599.8519 65.8124 657668.9038 6860605.1556 65.8124 657668.9037 6860605.1555 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_003_s22">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657683.1509 6860599.8518 35.0001 657686.5962 6860609.1069 35.0001 657686.5963 6860609.1070 65.8124 657683.1510 6860599.8519 65.8124 657683.1509 6860599.8518 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_003_s23">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657686.5962 6860609.1069 35.0001 657672.3489 6860614.4106 35.0001 657672.3491 6860614.4106 65.8124 657686.5963 6860609.1070 65.8124 657686.5962 6860609.1069 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_003_s24">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657672.3489 6860614.4106 35.0001 657668.9037 6860605.1555 35.0001 657668.9038 6860605.1556 65.8124 657672.3491 6860614.4106 65.8124 657672.3489 6860614.4106 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_003_s25">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657668.9038 6860605.1556 65.8124 657683.1510 6860599.8519 65.8124 657686.5963 6860609.1070 65.8124 657672.3491 6860614.4106 65.8124 657668.9038 6860605.1556 65.8124</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_006">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_006_s26">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657683.9296 6860632.0554 35.0000 657687.0958 6860640.5608 35.0000 657698.9332 6860636.1543 35.0000 657695.7670 6860627.6488 35.0000 657683.9296 6860632.0554 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s27">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657683.9296 6860632.0554 35.0000 657695.7670 6860627.6488 35.0000 657695.7670 6860627.6488 70.1264 657683.9297 6860632.0553 70.1265 657683.9296 6860632.0554 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s28">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657695.7670 6860627.6488 35.0000 657698.9332 6860636.1543 35.0000 657698.9332 6860636.1542 70.1264 657695.7670 6860627.6488 70.1264 657695.7670 6860627.6488 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s29">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.9332 6860636.1543 35.0000 657687.0958 6860640.5608 35.0000 657687.0959 6860640.5608 70.1265 657698.9332 6860636.1542 70.1264 657698.9332 6860636.1543 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s30">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657687.0958 6860640.5608 35.0000 657683.9296 6860632.0554 35.0000 657683.9297 6860632.0553 70.1265 657687.0959 6860640.5608 70.1265 657687.0958 6860640.5608 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_006_s31">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657683.9297 6860632.0553 70.1265 657695.7670 6860627.6488 70.1264 657698.9332 6860636.1542 70.1264 657687.0959 6860640.5608 70.1265 657683.9297 6860632.0553 70.1265</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_007">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_007_s32">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657686.1580 6860640.9099 35.0000 657691.9530 6860656.4770 35.0001 657703.4279 6860652.2054 35.0001 657697.6330 6860636.6383 35.0000 657686.1580 6860640.9099 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s33">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657686.1580 6860640.9099 35.0000 657697.6330 6860636.6383 35.0000 657697.6330 6860636.6383 43.5761 657691.8955 6860638.7741 48.8189 657686.1581 6860640.9099 43.5761 657686.1580 6860640.9099 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s34">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657697.6330 6860636.6383 35.0000 657703.4279 6860652.2054 35.0001 657703.4279 6860652.2054 43.5761 657697.6330 6860636.6383 43.5761 657697.6330 6860636.6383 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s35">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657703.4279 6860652.2054 35.0001 657691.9530 6860656.4770 35.0001 657691.9530 6860656.4770 43.5761 657697.6905 6860654.3412 48.8189 657703.4279 6860652.2054 43.5761 657703.4279 6860652.2054 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s36">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657691.9530 6860656.4770 35.0001 657686.1580 6860640.9099 35.0000 657686.1581 6860640.9099 43.5761 657691.9530 6860656.4770 43.5761 657691.9530 6860656.4770 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_007_s37">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657686.1581 6860640.9099 43.5761 657691.8955 6860638.7741 48.8189 657697.6905 6860654.3412 48.8189 657691.9530 6860656.4770 43.5761 657686.1581 6860640.9099 43.5761</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_007_s38">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657697.6330 6860636.6383 43.5761 657703.4279 6860652.2054 43.5761 657697.6905 6860654.3412 48.8189 657691.8955 6860638.7741 48.8189 657697.6330 6860636.6383 43.5761</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_008">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_008_s39">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657690.0710 6860657.1776 35.0001 657695.4321 6860671.5794 35.0002 657710.0893 6860666.1231 35.0001 657704.7282 6860651.7214 35.0000 657690.0710 6860657.1776 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s40">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657690.0710 6860657.1776 35.0001 657704.7282 6860651.7214 35.0000 657704.7282 6860651.7213 61.6702 657697.3996 6860654.4494 67.9035 657690.0710 6860657.1775 61.6702 657690.0710 6860657.1776 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s41">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.7282 6860651.7214 35.0000 657710.0893 6860666.1231 35.0001 657710.0893 6860666.1229 61.6702 657704.7282 6860651.7213 61.6702 657704.7282 6860651.7214 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s42">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.0893 6860666.1231 35.0001 657695.4321 6860671.5794 35.0002 657695.4322 6860671.5792 61.6703 657702.7608 6860668.8510 67.9036 657710.0893 6860666.1229 61.6702 657710.0893 6860666.1231 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s43">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657695.4321 6860671.5794 35.0002 657690.0710 6860657.1776 35.0001 657690.0710 6860657.1775 61.6702 657695.4322 6860671.5792 61.6703 657695.4321 6860671.5794 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_008_s44">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657690.0710 6860657.1775 61.6702 657697.3996 6860654.4494 67.9035 657702.7608 6860668.8510 67.9036 657695.4322 6860671.5792 61.6703 657690.0710 6860657.1775 61.6702</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_008_s45">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.7282 6860651.7213 61.6702 657710.0893 6860666.1229 61.6702 657702.7608 6860668.8510 67.9036 657697.3996 6860654.4494 67.9035 657704.7282 6860651.7213 61.6702</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_009">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_009_s46">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.2208 6860670.5413 35.0002 657706.1594 6860691.8668 35.0003 657718.0279 6860687.4486 35.0003 657710.0893 6860666.1231 35.0001 657698.2208 6860670.5413 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s47">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.2208 6860670.5413 35.0002 657710.0893 6860666.1231 35.0001 657710.0893 6860666.1229 62.0399 657704.1551 6860668.3320 66.1686 657698.2209 6860670.5411 62.0400 657698.2208 6860670.5413 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s48">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.0893 6860666.1231 35.0001 657718.0279 6860687.4486 35.0003 657718.0279 6860687.4484 62.0401 657710.0893 6860666.1229 62.0399 657710.0893 6860666.1231 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s49">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657718.0279 6860687.4486 35.0003 657706.1594 6860691.8668 35.0003 657706.1594 6860691.8665 62.0401 657712.0936 6860689.6574 66.1688 657718.0279 6860687.4484 62.0401 657718.0279 6860687.4486 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s50">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657706.1594 6860691.8668 35.0003 657698.2208 6860670.5413 35.0002 657698.2209 6860670.5411 62.0400 657706.1594 6860691.8665 62.0401 657706.1594 6860691.8668 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_009_s51">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.2209 6860670.5411 62.0400 657704.1551 6860668.3320 66.1686 657712.0936 6860689.6574 66.1688 657706.1594 6860691.8665 62.0401 657698.2209 6860670.5411 62.0400</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_009_s52">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.0893 6860666.1229 62.0399 657718.0279 6860687.4484 62.0401 657712.0936 6860689.6574 66.1688 657704.1551 6860668.3320 66.1686 657710.0893 6860666.1229 62.0399</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_010">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_010_s53">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.8222 6860692.3646 35.0003 657707.8843 6860700.5903 35.0004 657720.5659 6860695.8695 35.0004 657717.5038 6860687.6437 35.0003 657704.8222 6860692.3646 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s54">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.8222 6860692.3646 35.0003 657717.5038 6860687.6437 35.0003 657717.5037 6860687.6435 60.2789 657711.1629 6860690.0038 64.7414 657704.8222 6860692.3643 60.2790 657704.8222 6860692.3646 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s55">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657717.5038 6860687.6437 35.0003 657720.5659 6860695.8695 35.0004 657720.5658 6860695.8692 60.2790 657717.5037 6860687.6435 60.2789 657717.5038 6860687.6437 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s56">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657720.5659 6860695.8695 35.0004 657707.8843 6860700.5903 35.0004 657707.8842 6860700.5900 60.2791 657714.2250 6860698.2295 64.7415 657720.5658 6860695.8692 60.2790 657720.5659 6860695.8695 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s57">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657707.8843 6860700.5903 35.0004 657704.8222 6860692.3646 35.0003 657704.8222 6860692.3643 60.2790 657707.8842 6860700.5900 60.2791 657707.8843 6860700.5903 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_010_s58">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.8222 6860692.3643 60.2790 657711.1629 6860690.0038 64.7414 657714.2250 6860698.2295 64.7415 657707.8842 6860700.5900 60.2791 657704.8222 6860692.3643 60.2790</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_010_s59">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657717.5037 6860687.6435 60.2789 657720.5658 6860695.8692 60.2790 657714.2250 6860698.2295 64.7415 657711.1629 6860690.0038 64.7414 657717.5037 6860687.6435 60.2789</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_011">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_011_s60">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657689.1213 6860558.2075 35.0004 657693.5347 6860570.0633 35.0003 657703.3076 6860566.4253 35.0003 657698.8941 6860554.5694 35.0004 657689.1213 6860558.2075 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s61">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657689.1213 6860558.2075 35.0004 657698.8941 6860554.5694 35.0004 657698.8942 6860554.5698 67.9933 657689.1214 6860558.2078 67.9933 657689.1213 6860558.2075 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s62">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.8941 6860554.5694 35.0004 657703.3076 6860566.4253 35.0003 657703.3076 6860566.4256 67.9932 657698.8942 6860554.5698 67.9933 657698.8941 6860554.5694 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s63">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657703.3076 6860566.4253 35.0003 657693.5347 6860570.0633 35.0003 657693.5348 6860570.0636 67.9932 657703.3076 6860566.4256 67.9932 657703.3076 6860566.4253 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s64">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657693.5347 6860570.0633 35.0003 657689.1213 6860558.2075 35.0004 657689.1214 6860558.2078 67.9933 657693.5348 6860570.0636 67.9932 657693.5347 6860570.0633 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_011_s65">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657689.1214 6860558.2078 67.9933 657698.8942 6860554.5698 67.9933 657703.3076 6860566.4256 67.9932 657693.5348 6860570.0636 67.9932 657689.1214 6860558.2078 67.9933</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_012">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_012_s66">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657693.5347 6860570.0633 35.0003 657696.7598 6860578.7268 35.0002 657708.3319 6860574.4191 35.0002 657705.1068 6860565.7555 35.0003 657693.5347 6860570.0633 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_012_s67">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657693.5347 6860570.0633 35.0003 657705.1068 6860565.7555 35.0003 657705.1068 6860565.7558 60.5918 657693.5348 6860570.0635 60.5918 657693.5347 6860570.0633 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_012_s68">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657705.1068 6860565.7555 35.0003 657708.3319 6860574.4191 35.0002 657708.3318 6860574.4193 60.5918 657705.1068 6860565.7558 60.5918 657705.1068 6860565.7555 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_012_s69">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657708.3319 6860574.4191 35.0002 657696.7598 6860578.7268 35.0002 657696.7598 6860578.7270 60.5917 657708.3318 6860574.4193 60.5918 657708.3319 6860574.4191 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_012_s70">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657696.7598 6860578.7268 35.0002 657693.5347 6860570.0633 35.0003 657693.5348 6860570.0635 60.5918 657696.7598 6860578.7270 60.5917 657696.7598 6860578.7268 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_012_s71">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657693.5348 6860570.0635 60.5918 657705.1068 6860565.7558 60.5918 657708.3318 6860574.4193 60.5918 657696.7598 6860578.7270 60.5917 657693.5348 6860570.0635 60.5918</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_013">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_013_s72">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.1649 6860578.2038 35.0002 657704.2112 6860594.4460 35.0001 657715.6738 6860590.1790 35.0001 657709.6275 6860573.9367 35.0002 657698.1649 6860578.2038 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s73">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.1649 6860578.2038 35.0002 657709.6275 6860573.9367 35.0002 657709.6275 6860573.9370 70.5423 657698.1650 6860578.2040 70.5423 657698.1649 6860578.2038 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s74">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657709.6275 6860573.9367 35.0002 657715.6738 6860590.1790 35.0001 657715.6738 6860590.1792 70.5422 657709.6275 6860573.9370 70.5423 657709.6275 6860573.9367 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s75">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657715.6738 6860590.1790 35.0001 657704.2112 6860594.4460 35.0001 657704.2112 6860594.4462 70.5422 657715.6738 6860590.1792 70.5422 657715.6738 6860590.1790 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s76">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.2112 6860594.4460 35.0001 657698.1649 6860578.2038 35.0002 657698.1650 6860578.2040 70.5423 657704.2112 6860594.4462 70.5422 657704.2112 6860594.4460 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_013_s77">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.1650 6860578.2040 70.5423 657709.6275 6860573.9370 70.5423 657715.6738 6860590.1792 70.5422 657704.2112 6860594.4462 70.5422 657698.1650 6860578.2040 70.5423</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_014">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_014_s78">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657702.8061 6860594.9691 35.0001 657707.1610 6860606.6676 35.0000 657721.8232 6860601.2095 35.0001 657717.4683 6860589.5109 35.0001 657702.8061 6860594.9691 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s79">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657702.8061 6860594.9691 35.0001 657717.4683 6860589.5109 35.0001 657717.4683 6860589.5111 61.0139 657710.1372 6860592.2402 67.9742 657702.8061 6860594.9692 61.0139 657702.8061 6860594.9691 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s80">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657717.4683 6860589.5109 35.0001 657721.8232 6860601.2095 35.0001 657721.8231 6860601.2096 61.0139 657717.4683 6860589.5111 61.0139 657717.4683 6860589.5109 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s81">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657721.8232 6860601.2095 35.0001 657707.1610 6860606.6676 35.0000 657707.1610 6860606.6677 61.0138 657714.4920 6860603.9387 67.9742 657721.8231 6860601.2096 61.0139 657721.8232 6860601.2095 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s82">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657707.1610 6860606.6676 35.0000 657702.8061 6860594.9691 35.0001 657702.8061 6860594.9692 61.0139 657707.1610 6860606.6677 61.0138 657707.1610 6860606.6676 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_014_s83">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657702.8061 6860594.9692 61.0139 657710.1372 6860592.2402 67.9742 657714.4920 6860603.9387 67.9742 657707.1610 6860606.6677 61.0138 657702.8061 6860594.9692 61.0139</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_014_s84">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657717.4683 6860589.5111 61.0139 657721.8231 6860601.2096 61.0139 657714.4920 6860603.9387 67.9742 657710.1372 6860592.2402 67.9742 657717.4683 6860589.5111 61.0139</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_015">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_015_s85">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657709.6436 6860605.7435 35.0000 657713.1480 6860615.1573 35.0000 657726.2107 6860610.2946 35.0001 657722.7064 6860600.8808 35.0001 657709.6436 6860605.7435 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_015_s86">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657709.6436 6860605.7435 35.0000 657722.7064 6860600.8808 35.0001 657722.7063 6860600.8809 72.6578 657716.1749 6860603.3123 76.9092 657709.6436 6860605.7436 72.6577 657709.6436 6860605.7435 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_015_s87">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657722.7064 6860600.8808 35.0001 657726.2107 6860610.2946 35.0001 657726.2106 6860610.2947 72.6577 657722.7063 6860600.8809 72.6578 657722.7064 6860600.8808 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_015_s88">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657726.2107 6860610.2946 35.0001 657713.1480 6860615.1573 35.0000 657713.1480 6860615.1574 72.6577 657719.6793 6860612.7260 76.9092 657726.2106 6860610.2947 72.6577 657726.2107 6860610.2946 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_015_s89">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657713.1480 6860615.1573 35.0000 657709.6436 6860605.7435 35.0000 657709.6436 6860605.7436 72.6577 657713.1480 6860615.1574 72.6577 657713.1480 6860615.1573 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_015_s90">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657709.6436 6860605.7436 72.6577 657716.1749 6860603.3123 76.9092 657719.6793 6860612.7260 76.9092 657713.1480 6860615.1574 72.6577 657709.6436 6860605.7436 72.6577</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_015_s91">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657722.7063 6860600.8809 72.6578 657726.2106 6860610.2947 72.6577 657719.6793 6860612.7260 76.9092 657716.1749 6860603.3123 76.9092 657722.7063 6860600.8809 72.6578</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_016">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_016_s92">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.6654 6860616.0815 35.0000 657716.4144 6860631.5252 35.0000 657727.7199 6860627.3166 35.0000 657721.9709 6860611.8729 35.0000 657710.6654 6860616.0815 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_016_s93">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.6654 6860616.0815 35.0000 657721.9709 6860611.8729 35.0000 657721.9709 6860611.8729 42.7707 657710.6653 6860616.0815 42.7707 657710.6654 6860616.0815 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_016_s94">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657721.9709 6860611.8729 35.0000 657727.7199 6860627.3166 35.0000 657727.7199 6860627.3166 42.7707 657721.9709 6860611.8729 42.7707 657721.9709 6860611.8729 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_016_s95">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657727.7199 6860627.3166 35.0000 657716.4144 6860631.5252 35.0000 657716.4144 6860631.5252 42.7707 657727.7199 6860627.3166 42.7707 657727.7199 6860627.3166 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_016_s96">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657716.4144 6860631.5252 35.0000 657710.6654 6860616.0815 35.0000 657710.6653 6860616.0815 42.7707 657716.4144 6860631.5252 42.7707 657716.4144 6860631.5252 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_016_s97">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.6653 6860616.0815 42.7707 657721.9709 6860611.8729 42.7707 657727.7199 6860627.3166 42.7707 657716.4144 6860631.5252 42.7707 657710.6653 6860616.0815 42.7707</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_017">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_017_s98">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657716.4144 6860631.5252 35.0000 657721.5690 6860645.3720 35.0000 657735.9320 6860640.0253 35.0001 657730.7774 6860626.1784 35.0001 657716.4144 6860631.5252 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_017_s99">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657716.4144 6860631.5252 35.0000 657730.7774 6860626.1784 35.0001 657730.7773 6860626.1784 45.0421 657716.4144 6860631.5252 45.0421 657716.4144 6860631.5252 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_017_s100">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657730.7774 6860626.1784 35.0001 657735.9320 6860640.0253 35.0001 657735.9319 6860640.0252 45.0422 657730.7773 6860626.1784 45.0421 657730.7774 6860626.1784 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_017_s101">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657735.9320 6860640.0253 35.0001 657721.5690 6860645.3720 35.0000 657721.5690 6860645.3720 45.0421 657735.9319 6860640.0252 45.0422 657735.9320 6860640.0253 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_017_s102">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657721.5690 6860645.3720 35.0000 657716.4144 6860631.5252 35.0000 657716.4144 6860631.5252 45.0421 657721.5690 6860645.3720 45.0421 657721.5690 6860645.3720 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_017_s103">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657716.4144 6860631.5252 45.0421 657730.7773 6860626.1784 45.0421 657735.9319 6860640.0252 45.0422 657721.5690 6860645.3720 45.0421 657716.4144 6860631.5252 45.0421</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_018">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_018_s104">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657721.5690 6860645.3720 35.0000 657724.8523 6860654.1919 35.0001 657734.3004 6860650.6748 35.0001 657731.0171 6860641.8548 35.0001 657721.5690 6860645.3720 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_018_s105">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657721.5690 6860645.3720 35.0000 657731.0171 6860641.8548 35.0001 657731.0171 6860641.8548 43.2326 657721.5690 6860645.3720 43.2326 657721.5690 6860645.3720 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_018_s106">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657731.0171 6860641.8548 35.0001 657734.3004 6860650.6748 35.0001 657734.3004 6860650.6748 43.2327 657731.0171 6860641.8548 43.2326 657731.0171 6860641.8548 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_018_s107">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657734.3004 6860650.6748 35.0001 657724.8523 6860654.1919 35.0001 657724.8522 6860654.1919 43.2326 657734.3004 6860650.6748 43.2327 657734.3004 6860650.6748 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_018_s108">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657724.8523 6860654.1919 35.0001 657721.5690 6860645.3720 35.0000 657721.5690 6860645.3720 43.2326 657724.8522 6860654.1919 43.2326 657724.8523 6860654.1919 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_018_s109">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657721.5690 6860645.3720 43.2326 657731.0171 6860641.8548 43.2326 657734.3004 6860650.6748 43.2327 657724.8522 6860654.1919 43.2326 657721.5690 6860645.3720 43.2326</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_019">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_019_s110">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657724.8523 6860654.1919 35.0001 657729.9697 6860667.9389 35.0002 657742.6236 6860663.2284 35.0002 657737.5061 6860649.4814 35.0001 657724.8523 6860654.1919 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_019_s111">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657724.8523 6860654.1919 35.0001 657737.5061 6860649.4814 35.0001 657737.5060 6860649.4813 70.5306 657731.1790 6860651.8365 75.0409 657724.8522 6860654.1918 70.5306 657724.8523 6860654.1919 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_019_s112">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657737.5061 6860649.4814 35.0001 657742.6236 6860663.2284 35.0002 657742.6234 6860663.2282 70.5307 657737.5060 6860649.4813 70.5306 657737.5061 6860649.4814 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_019_s113">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657742.6236 6860663.2284 35.0002 657729.9697 6860667.9389 35.0002 657729.9695 6860667.9387 70.5307 657736.2964 6860665.5834 75.0410 657742.6234 6860663.2282 70.5307 657742.6236 6860663.2284 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_019_s114">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657729.9697 6860667.9389 35.0002 657724.8523 6860654.1919 35.0001 657724.8522 6860654.1918 70.5306 657729.9695 6860667.9387 70.5307 657729.9697 6860667.9389 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_019_s115">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657724.8522 6860654.1918 70.5306 657731.1790 6860651.8365 75.0409 657736.2964 6860665.5834 75.0410 657729.9695 6860667.9387 70.5307 657724.8522 6860654.1918 70.5306</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_019_s116">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657737.5060 6860649.4813 70.5306 657742.6234 6860663.2282 70.5307 657736.2964 6860665.5834 75.0410 657731.1790 6860651.8365 75.0409 657737.5060 6860649.4813 70.5306</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_020">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_020_s117">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657729.9697 6860667.9389 35.0002 657733.4568 6860677.3064 35.0003 657747.3782 6860672.1241 35.0003 657743.8911 6860662.7566 35.0002 657729.9697 6860667.9389 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_020_s118">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657729.9697 6860667.9389 35.0002 657743.8911 6860662.7566 35.0002 657743.8910 6860662.7565 46.3429 657736.9303 6860665.3476 51.0119 657729.9696 6860667.9388 46.3429 657729.9697 6860667.9389 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_020_s119">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657743.8911 6860662.7566 35.0002 657747.3782 6860672.1241 35.0003 657747.3782 6860672.1240 46.3430 657743.8910 6860662.7565 46.3429 657743.8911 6860662.7566 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_020_s120">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657747.3782 6860672.1241 35.0003 657733.4568 6860677.3064 35.0003 657733.4568 6860677.3064 46.3430 657740.4174 6860674.7151 51.0119 657747.3782 6860672.1240 46.3430 657747.3782 6860672.1241 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_020_s121">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.4568 6860677.3064 35.0003 657729.9697 6860667.9389 35.0002 657729.9696 6860667.9388 46.3429 657733.4568 6860677.3064 46.3430 657733.4568 6860677.3064 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_020_s122">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657729.9696 6860667.9388 46.3429 657736.9303 6860665.3476 51.0119 657740.4174 6860674.7151 51.0119 657733.4568 6860677.3064 46.3430 657729.9696 6860667.9388 46.3429</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_020_s123">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657743.8910 6860662.7565 46.3429 657747.3782 6860672.1240 46.3430 657740.4174 6860674.7151 51.0119 657736.9303 6860665.3476 51.0119 657743.8910 6860662.7565 46.3429</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
  <core:cityObjectMember>
    <bldg:Building gml:id="building_021">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_021_s124">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.4568 6860677.3064 35.0003 657737.1373 6860687.1932 35.0004 657751.0248 6860682.0235 35.0004 657747.3444 6860672.1367 35.0003 657733.4568 6860677.3064 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_021_s125">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.4568 6860677.3064 35.0003 657747.3444 6860672.1367 35.0003 657747.3442 6860672.1365 62.9567 657740.4004 6860674.7213 68.8348 657733.4567 6860677.3062 62.9567 657733.4568 6860677.3064 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_021_s126">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657747.3444 6860672.1367 35.0003 657751.0248 6860682.0235 35.0004 657751.0246 6860682.0232 62.9568 657747.3442 6860672.1365 62.9567 657747.3444 6860672.1367 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_021_s127">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657751.0248 6860682.0235 35.0004 657737.1373 6860687.1932 35.0004 657737.1371 6860687.1930 62.9568 657744.0808 6860684.6080 68.8349 657751.0246 6860682.0232 62.9568 657751.0248 6860682.0235 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_021_s128">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657737.1373 6860687.1932 35.0004 657733.4568 6860677.3064 35.0003 657733.4567 6860677.3062 62.9567 657737.1371 6860687.1930 62.9568 657737.1373 6860687.1932 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_021_s129">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.4567 6860677.3062 62.9567 657740.4004 6860674.7213 68.8348 657744.0808 6860684.6080 68.8349 657737.1371 6860687.1930 62.9568 657733.4567 6860677.3062 62.9567</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_021_s130">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657747.3442 6860672.1365 62.9567 657751.0246 6860682.0232 62.9568 657744.0808 6860684.6080 68.8349 657740.4004 6860674.7213 68.8348 657747.3442 6860672.1365 62.9567</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
</core:CityModel>
