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
                      <gml:posList>657661.0564 6860568.6548 35.0004 657668.1227 6860587.6370 35.0002 657677.9919 6860583.9632 35.0002 657670.9256 6860564.9809 35.0004 657661.0564 6860568.6548 35.0004</gml:posList>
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
                      <gml:posList>657661.0564 6860568.6548 35.0004 657670.9256 6860564.9809 35.0004 657670.9256 6860564.9810 43.1836 657665.9911 6860566.8180 46.6937 657661.0565 6860568.6549 43.1836 657661.0564 6860568.6548 35.0004</gml:posList>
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
                      <gml:posList>657670.9256 6860564.9809 35.0004 657677.9919 6860583.9632 35.0002 657677.9919 6860583.9632 43.1834 657670.9256 6860564.9810 43.1836 657670.9256 6860564.9809 35.0004</gml:posList>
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
                      <gml:posList>657677.9919 6860583.9632 35.0002 657668.1227 6860587.6370 35.0002 657668.1227 6860587.6371 43.1834 657673.0573 6860585.8002 46.6935 657677.9919 6860583.9632 43.1834 657677.9919 6860583.9632 35.0002</gml:posList>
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
                      <gml:posList>657668.1227 6860587.6370 35.0002 657661.0564 6860568.6548 35.0004 657661.0565 6860568.6549 43.1836 657668.1227 6860587.6371 43.1834 657668.1227 6860587.6370 35.0002</gml:posList>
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
                      <gml:posList>657661.0565 6860568.6549 43.1836 657665.9911 6860566.8180 46.6937 657673.0573 6860585.8002 46.6935 657668.1227 6860587.6371 43.1834 657661.0565 6860568.6549 43.1836</gml:posList>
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
                      <gml:posList>657670.9256 6860564.9810 43.1836 657677.9919 6860583.9632 43.1834 657673.0573 6860585.8002 46.6935 657665.9911 6860566.8180 46.6937 657670.9256 6860564.9810 43.1836</gml:posList>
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
                      <gml:posList>657667.4990 6860587.8692 35.0002 657674.8649 6860607.6564 35.0001 657686.6865 6860603.2557 35.0001 657679.3206 6860583.4685 35.0002 657667.4990 6860587.8692 35.0002</gml:posList>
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
                      <gml:posList>657667.4990 6860587.8692 35.0002 657679.3206 6860583.4685 35.0002 657679.3207 6860583.4688 74.9716 657667.4992 6860587.8695 74.9717 657667.4990 6860587.8692 35.0002</gml:posList>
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
                      <gml:posList>657679.3206 6860583.4685 35.0002 657686.6865 6860603.2557 35.0001 657686.6866 6860603.2558 74.9715 657679.3207 6860583.4688 74.9716 657679.3206 6860583.4685 35.0002</gml:posList>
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
                      <gml:posList>657686.6865 6860603.2557 35.0001 657674.8649 6860607.6564 35.0001 657674.8651 6860607.6565 74.9715 657686.6866 6860603.2558 74.9715 657686.6865 6860603.2557 35.0001</gml:posList>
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
                      <gml:posList>657674.8649 6860607.6564 35.0001 657667.4990 6860587.8692 35.0002 657667.4992 6860587.8695 74.9717 657674.8651 6860607.6565 74.9715 657674.8649 6860607.6564 35.0001</gml:posList>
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
                      <gml:posList>657667.4992 6860587.8695 74.9717 657679.3207 6860583.4688 74.9716 657686.6866 6860603.2558 74.9715 657674.8651 6860607.6565 74.9715 657667.4992 6860587.8695 74.9717</gml:posList>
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
        <bldg:GroundSurface gml:id="building_002_s13">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657672.8744 6860608.3973 35.0001 657677.8899 6860621.8706 35.0001 657691.7020 6860616.7290 35.0000 657686.6865 6860603.2557 35.0001 657672.8744 6860608.3973 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_002_s14">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657672.8744 6860608.3973 35.0001 657686.6865 6860603.2557 35.0001 657686.6866 6860603.2558 66.1709 657672.8745 6860608.3974 66.1710 657672.8744 6860608.3973 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_002_s15">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657686.6865 6860603.2557 35.0001 657691.7020 6860616.7290 35.0000 657691.7021 6860616.7290 66.1709 657686.6866 6860603.2558 66.1709 657686.6865 6860603.2557 35.0001</gml:posList>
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
                      <gml:posList>657691.7020 6860616.7290 35.0000 657677.8899 6860621.8706 35.0001 657677.8901 6860621.8707 66.1709 657691.7021 6860616.7290 66.1709 657691.7020 6860616.7290 35.0000</gml:posList>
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
                      <gml:posList>657677.8899 6860621.8706 35.0001 657672.8744 6860608.3973 35.0001 657672.8745 6860608.3974 66.1710 657677.8901 6860621.8707 66.1709 657677.8899 6860621.8706 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_002_s18">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657672.8745 6860608.3974 66.1710 657686.6866 6860603.2558 66.1709 657691.7021 6860616.7290 66.1709 657677.8901 6860621.8707 66.1709 657672.8745 6860608.3974 66.1710</gml:posList>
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
        <bldg:GroundSurface gml:id="building_003_s19">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657676.7932 6860622.2789 35.0001 657684.2570 6860642.3292 35.0001 657696.7569 6860637.6760 35.0000 657689.2930 6860617.6258 35.0000 657676.7932 6860622.2789 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_003_s20">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657676.7932 6860622.2789 35.0001 657689.2930 6860617.6258 35.0000 657689.2930 6860617.6258 51.0224 657683.0432 6860619.9524 55.2443 657676.7932 6860622.2789 51.0225 657676.7932 6860622.2789 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_003_s21">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657689.2930 6860617.6258 35.0000 657696.7569 6860637.6760 35.0000 657696.7569 6860637.6760 51.0224 657689.2930 6860617.6258 51.0224 657689.2930 6860617.6258 35.0000</gml:posList>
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
                      <gml:posList>657696.7569 6860637.6760 35.0000 657684.2570 6860642.3292 35.0001 657684.2571 6860642.3291 51.0225 657690.5070 6860640.0026 55.2443 657696.7569 6860637.6760 51.0224 657696.7569 6860637.6760 35.0000</gml:posList>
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
                      <gml:posList>657684.2570 6860642.3292 35.0001 657676.7932 6860622.2789 35.0001 657676.7932 6860622.2789 51.0225 657684.2571 6860642.3291 51.0225 657684.2570 6860642.3292 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_003_s24">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657676.7932 6860622.2789 51.0225 657683.0432 6860619.9524 55.2443 657690.5070 6860640.0026 55.2443 657684.2571 6860642.3291 51.0225 657676.7932 6860622.2789 51.0225</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_003_s25">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657689.2930 6860617.6258 51.0224 657696.7569 6860637.6760 51.0224 657690.5070 6860640.0026 55.2443 657683.0432 6860619.9524 55.2443 657689.2930 6860617.6258 51.0224</gml:posList>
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
    <bldg:Building gml:id="building_004">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_004_s26">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657684.6496 6860642.1830 35.0001 657688.9950 6860653.8559 35.0001 657703.5112 6860648.4522 35.0000 657699.1659 6860636.7792 35.0000 657684.6496 6860642.1830 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_004_s27">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657684.6496 6860642.1830 35.0001 657699.1659 6860636.7792 35.0000 657699.1659 6860636.7792 67.9123 657691.9078 6860639.4811 74.1420 657684.6497 6860642.1829 67.9124 657684.6496 6860642.1830 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_004_s28">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657699.1659 6860636.7792 35.0000 657703.5112 6860648.4522 35.0000 657703.5112 6860648.4520 67.9123 657699.1659 6860636.7792 67.9123 657699.1659 6860636.7792 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_004_s29">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657703.5112 6860648.4522 35.0000 657688.9950 6860653.8559 35.0001 657688.9950 6860653.8558 67.9124 657696.2531 6860651.1539 74.1420 657703.5112 6860648.4520 67.9123 657703.5112 6860648.4522 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_004_s30">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657688.9950 6860653.8559 35.0001 657684.6496 6860642.1830 35.0001 657684.6497 6860642.1829 67.9124 657688.9950 6860653.8558 67.9124 657688.9950 6860653.8559 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_004_s31">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657684.6497 6860642.1829 67.9124 657691.9078 6860639.4811 74.1420 657696.2531 6860651.1539 74.1420 657688.9950 6860653.8558 67.9124 657684.6497 6860642.1829 67.9124</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_004_s32">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657699.1659 6860636.7792 67.9123 657703.5112 6860648.4520 67.9123 657696.2531 6860651.1539 74.1420 657691.9078 6860639.4811 74.1420 657699.1659 6860636.7792 67.9123</gml:posList>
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
    <bldg:Building gml:id="building_005">
      <bldg:boundedBy>
        <bldg:GroundSurface gml:id="building_005_s33">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657693.9275 6860652.0198 35.0001 657698.0996 6860663.2274 35.0001 657707.6833 6860659.6598 35.0001 657703.5112 6860648.4522 35.0000 657693.9275 6860652.0198 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_005_s34">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657693.9275 6860652.0198 35.0001 657703.5112 6860648.4522 35.0000 657703.5112 6860648.4521 44.0901 657693.9275 6860652.0197 44.0901 657693.9275 6860652.0198 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_005_s35">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657703.5112 6860648.4522 35.0000 657707.6833 6860659.6598 35.0001 657707.6833 6860659.6598 44.0902 657703.5112 6860648.4521 44.0901 657703.5112 6860648.4522 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_005_s36">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657707.6833 6860659.6598 35.0001 657698.0996 6860663.2274 35.0001 657698.0997 6860663.2274 44.0902 657707.6833 6860659.6598 44.0902 657707.6833 6860659.6598 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_005_s37">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.0996 6860663.2274 35.0001 657693.9275 6860652.0198 35.0001 657693.9275 6860652.0197 44.0901 657698.0997 6860663.2274 44.0902 657698.0996 6860663.2274 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_005_s38">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657693.9275 6860652.0197 44.0901 657703.5112 6860648.4521 44.0901 657707.6833 6860659.6598 44.0902 657698.0997 6860663.2274 44.0902 657693.9275 6860652.0197 44.0901</gml:posList>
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
        <bldg:GroundSurface gml:id="building_006_s39">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657697.6050 6860663.4115 35.0001 657703.5138 6860679.2842 35.0002 657713.5921 6860675.5325 35.0002 657707.6833 6860659.6598 35.0001 657697.6050 6860663.4115 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s40">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657697.6050 6860663.4115 35.0001 657707.6833 6860659.6598 35.0001 657707.6833 6860659.6597 49.9471 657697.6051 6860663.4114 49.9471 657697.6050 6860663.4115 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s41">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657707.6833 6860659.6598 35.0001 657713.5921 6860675.5325 35.0002 657713.5920 6860675.5324 49.9472 657707.6833 6860659.6597 49.9471 657707.6833 6860659.6598 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s42">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657713.5921 6860675.5325 35.0002 657703.5138 6860679.2842 35.0002 657703.5138 6860679.2841 49.9473 657713.5920 6860675.5324 49.9472 657713.5921 6860675.5325 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_006_s43">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657703.5138 6860679.2842 35.0002 657697.6050 6860663.4115 35.0001 657697.6051 6860663.4114 49.9471 657703.5138 6860679.2841 49.9473 657703.5138 6860679.2842 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_006_s44">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657697.6051 6860663.4114 49.9471 657707.6833 6860659.6597 49.9471 657713.5920 6860675.5324 49.9472 657703.5138 6860679.2841 49.9473 657697.6051 6860663.4114 49.9471</gml:posList>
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
        <bldg:GroundSurface gml:id="building_007_s45">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657699.0830 6860680.9336 35.0002 657703.2867 6860692.2260 35.0003 657717.7957 6860686.8249 35.0003 657713.5921 6860675.5325 35.0002 657699.0830 6860680.9336 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s46">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657699.0830 6860680.9336 35.0002 657713.5921 6860675.5325 35.0002 657713.5920 6860675.5323 60.5670 657706.3375 6860678.2328 65.8253 657699.0831 6860680.9334 60.5671 657699.0830 6860680.9336 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s47">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657713.5921 6860675.5325 35.0002 657717.7957 6860686.8249 35.0003 657717.7957 6860686.8246 60.5671 657713.5920 6860675.5323 60.5670 657713.5921 6860675.5325 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s48">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657717.7957 6860686.8249 35.0003 657703.2867 6860692.2260 35.0003 657703.2867 6860692.2257 60.5672 657710.5412 6860689.5251 65.8254 657717.7957 6860686.8246 60.5671 657717.7957 6860686.8249 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_007_s49">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657703.2867 6860692.2260 35.0003 657699.0830 6860680.9336 35.0002 657699.0831 6860680.9334 60.5671 657703.2867 6860692.2257 60.5672 657703.2867 6860692.2260 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_007_s50">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657699.0831 6860680.9334 60.5671 657706.3375 6860678.2328 65.8253 657710.5412 6860689.5251 65.8254 657703.2867 6860692.2257 60.5672 657699.0831 6860680.9334 60.5671</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_007_s51">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657713.5920 6860675.5323 60.5670 657717.7957 6860686.8246 60.5671 657710.5412 6860689.5251 65.8254 657706.3375 6860678.2328 65.8253 657713.5920 6860675.5323 60.5670</gml:posList>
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
        <bldg:GroundSurface gml:id="building_008_s52">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657707.6797 6860690.5906 35.0003 657710.9739 6860699.4401 35.0004 657721.0900 6860695.6744 35.0004 657717.7957 6860686.8249 35.0003 657707.6797 6860690.5906 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s53">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657707.6797 6860690.5906 35.0003 657717.7957 6860686.8249 35.0003 657717.7957 6860686.8246 62.0830 657707.6796 6860690.5904 62.0830 657707.6797 6860690.5906 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s54">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657717.7957 6860686.8249 35.0003 657721.0900 6860695.6744 35.0004 657721.0900 6860695.6741 62.0831 657717.7957 6860686.8246 62.0830 657717.7957 6860686.8249 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s55">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657721.0900 6860695.6744 35.0004 657710.9739 6860699.4401 35.0004 657710.9739 6860699.4398 62.0831 657721.0900 6860695.6741 62.0831 657721.0900 6860695.6744 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_008_s56">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.9739 6860699.4401 35.0004 657707.6797 6860690.5906 35.0003 657707.6796 6860690.5904 62.0830 657710.9739 6860699.4398 62.0831 657710.9739 6860699.4401 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_008_s57">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657707.6796 6860690.5904 62.0830 657717.7957 6860686.8246 62.0830 657721.0900 6860695.6741 62.0831 657710.9739 6860699.4398 62.0831 657707.6796 6860690.5904 62.0830</gml:posList>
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
        <bldg:GroundSurface gml:id="building_009_s58">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657691.3530 6860557.3767 35.0004 657695.0318 6860567.2591 35.0003 657708.0821 6860562.4010 35.0003 657704.4033 6860552.5186 35.0004 657691.3530 6860557.3767 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s59">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657691.3530 6860557.3767 35.0004 657704.4033 6860552.5186 35.0004 657704.4033 6860552.5187 41.4298 657697.8782 6860554.9478 45.9854 657691.3530 6860557.3768 41.4298 657691.3530 6860557.3767 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s60">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.4033 6860552.5186 35.0004 657708.0821 6860562.4010 35.0003 657708.0821 6860562.4011 41.4297 657704.4033 6860552.5187 41.4298 657704.4033 6860552.5186 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s61">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657708.0821 6860562.4010 35.0003 657695.0318 6860567.2591 35.0003 657695.0318 6860567.2592 41.4297 657701.5570 6860564.8302 45.9853 657708.0821 6860562.4011 41.4297 657708.0821 6860562.4010 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_009_s62">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657695.0318 6860567.2591 35.0003 657691.3530 6860557.3767 35.0004 657691.3530 6860557.3768 41.4298 657695.0318 6860567.2592 41.4297 657695.0318 6860567.2591 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_009_s63">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657691.3530 6860557.3768 41.4298 657697.8782 6860554.9478 45.9854 657701.5570 6860564.8302 45.9853 657695.0318 6860567.2592 41.4297 657691.3530 6860557.3768 41.4298</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_009_s64">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.4033 6860552.5187 41.4298 657708.0821 6860562.4011 41.4297 657701.5570 6860564.8302 45.9853 657697.8782 6860554.9478 45.9854 657704.4033 6860552.5187 41.4298</gml:posList>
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
        <bldg:GroundSurface gml:id="building_010_s65">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657692.8001 6860568.0898 35.0003 657696.5239 6860578.0931 35.0002 657706.4984 6860574.3800 35.0002 657702.7746 6860564.3768 35.0003 657692.8001 6860568.0898 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s66">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657692.8001 6860568.0898 35.0003 657702.7746 6860564.3768 35.0003 657702.7746 6860564.3770 61.2858 657697.7874 6860566.2336 65.6320 657692.8002 6860568.0901 61.2858 657692.8001 6860568.0898 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s67">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657702.7746 6860564.3768 35.0003 657706.4984 6860574.3800 35.0002 657706.4983 6860574.3802 61.2858 657702.7746 6860564.3770 61.2858 657702.7746 6860564.3768 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s68">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657706.4984 6860574.3800 35.0002 657696.5239 6860578.0931 35.0002 657696.5239 6860578.0933 61.2857 657701.5111 6860576.2368 65.6320 657706.4983 6860574.3802 61.2858 657706.4984 6860574.3800 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_010_s69">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657696.5239 6860578.0931 35.0002 657692.8001 6860568.0898 35.0003 657692.8002 6860568.0901 61.2858 657696.5239 6860578.0933 61.2857 657696.5239 6860578.0931 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_010_s70">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657692.8002 6860568.0901 61.2858 657697.7874 6860566.2336 65.6320 657701.5111 6860576.2368 65.6320 657696.5239 6860578.0933 61.2857 657692.8002 6860568.0901 61.2858</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_010_s71">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657702.7746 6860564.3770 61.2858 657706.4983 6860574.3802 61.2858 657701.5111 6860576.2368 65.6320 657697.7874 6860566.2336 65.6320 657702.7746 6860564.3770 61.2858</gml:posList>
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
        <bldg:GroundSurface gml:id="building_011_s72">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.5740 6860577.3299 35.0002 657704.4467 6860593.1057 35.0001 657718.8473 6860587.7450 35.0001 657712.9746 6860571.9692 35.0002 657698.5740 6860577.3299 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s73">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.5740 6860577.3299 35.0002 657712.9746 6860571.9692 35.0002 657712.9746 6860571.9693 46.6870 657705.7743 6860574.6497 51.8665 657698.5740 6860577.3300 46.6870 657698.5740 6860577.3299 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s74">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657712.9746 6860571.9692 35.0002 657718.8473 6860587.7450 35.0001 657718.8473 6860587.7451 46.6869 657712.9746 6860571.9693 46.6870 657712.9746 6860571.9692 35.0002</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s75">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657718.8473 6860587.7450 35.0001 657704.4467 6860593.1057 35.0001 657704.4467 6860593.1058 46.6869 657711.6470 6860590.4254 51.8664 657718.8473 6860587.7451 46.6869 657718.8473 6860587.7450 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_011_s76">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657704.4467 6860593.1057 35.0001 657698.5740 6860577.3299 35.0002 657698.5740 6860577.3300 46.6870 657704.4467 6860593.1058 46.6869 657704.4467 6860593.1057 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_011_s77">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657698.5740 6860577.3300 46.6870 657705.7743 6860574.6497 51.8665 657711.6470 6860590.4254 51.8664 657704.4467 6860593.1058 46.6869 657698.5740 6860577.3300 46.6870</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_011_s78">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657712.9746 6860571.9693 46.6870 657718.8473 6860587.7451 46.6869 657711.6470 6860590.4254 51.8664 657705.7743 6860574.6497 51.8665 657712.9746 6860571.9693 46.6870</gml:posList>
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
        <bldg:GroundSurface gml:id="building_013_s79">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.3372 6860613.6207 35.0000 657714.5198 6860624.8564 35.0000 657729.3122 6860619.3498 35.0001 657725.1296 6860608.1141 35.0001 657710.3372 6860613.6207 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s80">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.3372 6860613.6207 35.0000 657725.1296 6860608.1141 35.0001 657725.1295 6860608.1142 69.0633 657710.3372 6860613.6207 69.0633 657710.3372 6860613.6207 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s81">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657725.1296 6860608.1141 35.0001 657729.3122 6860619.3498 35.0001 657729.3121 6860619.3498 69.0633 657725.1295 6860608.1142 69.0633 657725.1296 6860608.1141 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s82">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657729.3122 6860619.3498 35.0001 657714.5198 6860624.8564 35.0000 657714.5197 6860624.8564 69.0633 657729.3121 6860619.3498 69.0633 657729.3122 6860619.3498 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_013_s83">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657714.5198 6860624.8564 35.0000 657710.3372 6860613.6207 35.0000 657710.3372 6860613.6207 69.0633 657714.5197 6860624.8564 69.0633 657714.5198 6860624.8564 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_013_s84">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657710.3372 6860613.6207 69.0633 657725.1295 6860608.1142 69.0633 657729.3121 6860619.3498 69.0633 657714.5197 6860624.8564 69.0633 657710.3372 6860613.6207 69.0633</gml:posList>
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
        <bldg:GroundSurface gml:id="building_014_s85">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657714.0034 6860625.0486 35.0000 657718.0181 6860635.8333 35.0000 657728.4400 6860631.9537 35.0000 657724.4253 6860621.1690 35.0000 657714.0034 6860625.0486 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s86">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657714.0034 6860625.0486 35.0000 657724.4253 6860621.1690 35.0000 657724.4253 6860621.1690 48.7416 657719.2143 6860623.1088 53.5130 657714.0034 6860625.0486 48.7416 657714.0034 6860625.0486 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s87">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657724.4253 6860621.1690 35.0000 657728.4400 6860631.9537 35.0000 657728.4400 6860631.9537 48.7416 657724.4253 6860621.1690 48.7416 657724.4253 6860621.1690 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s88">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657728.4400 6860631.9537 35.0000 657718.0181 6860635.8333 35.0000 657718.0181 6860635.8333 48.7416 657723.2290 6860633.8935 53.5130 657728.4400 6860631.9537 48.7416 657728.4400 6860631.9537 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_014_s89">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657718.0181 6860635.8333 35.0000 657714.0034 6860625.0486 35.0000 657714.0034 6860625.0486 48.7416 657718.0181 6860635.8333 48.7416 657718.0181 6860635.8333 35.0000</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_014_s90">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657714.0034 6860625.0486 48.7416 657719.2143 6860623.1088 53.5130 657723.2290 6860633.8935 53.5130 657718.0181 6860635.8333 48.7416 657714.0034 6860625.0486 48.7416</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_014_s91">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657724.4253 6860621.1690 48.7416 657728.4400 6860631.9537 48.7416 657723.2290 6860633.8935 53.5130 657719.2143 6860623.1088 53.5130 657724.4253 6860621.1690 48.7416</gml:posList>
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
                      <gml:posList>657723.4852 6860650.5196 35.0001 657727.2845 6860660.7255 35.0001 657742.1367 6860655.1967 35.0002 657738.3375 6860644.9907 35.0001 657723.4852 6860650.5196 35.0001</gml:posList>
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
                      <gml:posList>657723.4852 6860650.5196 35.0001 657738.3375 6860644.9907 35.0001 657738.3374 6860644.9907 45.9630 657730.9113 6860647.7551 50.9650 657723.4852 6860650.5195 45.9630 657723.4852 6860650.5196 35.0001</gml:posList>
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
                      <gml:posList>657738.3375 6860644.9907 35.0001 657742.1367 6860655.1967 35.0002 657742.1367 6860655.1966 45.9631 657738.3374 6860644.9907 45.9630 657738.3375 6860644.9907 35.0001</gml:posList>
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
                      <gml:posList>657742.1367 6860655.1967 35.0002 657727.2845 6860660.7255 35.0001 657727.2844 6860660.7255 45.9631 657734.7105 6860657.9610 50.9651 657742.1367 6860655.1966 45.9631 657742.1367 6860655.1967 35.0002</gml:posList>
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
                      <gml:posList>657727.2845 6860660.7255 35.0001 657723.4852 6860650.5196 35.0001 657723.4852 6860650.5195 45.9630 657727.2844 6860660.7255 45.9631 657727.2845 6860660.7255 35.0001</gml:posList>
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
                      <gml:posList>657723.4852 6860650.5195 45.9630 657730.9113 6860647.7551 50.9650 657734.7105 6860657.9610 50.9651 657727.2844 6860660.7255 45.9631 657723.4852 6860650.5195 45.9630</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_016_s98">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657738.3374 6860644.9907 45.9630 657742.1367 6860655.1966 45.9631 657734.7105 6860657.9610 50.9651 657730.9113 6860647.7551 50.9650 657738.3374 6860644.9907 45.9630</gml:posList>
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
        <bldg:GroundSurface gml:id="building_017_s99">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657727.2845 6860660.7255 35.0001 657733.0472 6860676.2060 35.0003 657743.2733 6860672.3992 35.0003 657737.5106 6860656.9188 35.0002 657727.2845 6860660.7255 35.0001</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_017_s100">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657727.2845 6860660.7255 35.0001 657737.5106 6860656.9188 35.0002 657737.5105 6860656.9187 55.7439 657727.2844 6860660.7254 55.7438 657727.2845 6860660.7255 35.0001</gml:posList>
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
                      <gml:posList>657737.5106 6860656.9188 35.0002 657743.2733 6860672.3992 35.0003 657743.2732 6860672.3991 55.7440 657737.5105 6860656.9187 55.7439 657737.5106 6860656.9188 35.0002</gml:posList>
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
                      <gml:posList>657743.2733 6860672.3992 35.0003 657733.0472 6860676.2060 35.0003 657733.0471 6860676.2058 55.7440 657743.2732 6860672.3991 55.7440 657743.2733 6860672.3992 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_017_s103">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.0472 6860676.2060 35.0003 657727.2845 6860660.7255 35.0001 657727.2844 6860660.7254 55.7438 657733.0471 6860676.2058 55.7440 657733.0472 6860676.2060 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_017_s104">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657727.2844 6860660.7254 55.7438 657737.5105 6860656.9187 55.7439 657743.2732 6860672.3991 55.7440 657733.0471 6860676.2058 55.7440 657727.2844 6860660.7254 55.7438</gml:posList>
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
        <bldg:GroundSurface gml:id="building_018_s105">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.0472 6860676.2060 35.0003 657736.8476 6860686.4151 35.0004 657747.0281 6860682.6254 35.0004 657743.2277 6860672.4162 35.0003 657733.0472 6860676.2060 35.0003</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:GroundSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_018_s106">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.0472 6860676.2060 35.0003 657743.2277 6860672.4162 35.0003 657743.2276 6860672.4161 47.3036 657738.1374 6860674.3110 52.1542 657733.0471 6860676.2059 47.3035 657733.0472 6860676.2060 35.0003</gml:posList>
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
                      <gml:posList>657743.2277 6860672.4162 35.0003 657747.0281 6860682.6254 35.0004 657747.0281 6860682.6253 47.3037 657743.2276 6860672.4161 47.3036 657743.2277 6860672.4162 35.0003</gml:posList>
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
                      <gml:posList>657747.0281 6860682.6254 35.0004 657736.8476 6860686.4151 35.0004 657736.8475 6860686.4150 47.3037 657741.9378 6860684.5201 52.1543 657747.0281 6860682.6253 47.3037 657747.0281 6860682.6254 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:WallSurface gml:id="building_018_s109">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657736.8476 6860686.4151 35.0004 657733.0472 6860676.2060 35.0003 657733.0471 6860676.2059 47.3035 657736.8475 6860686.4150 47.3037 657736.8476 6860686.4151 35.0004</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:WallSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_018_s110">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657733.0471 6860676.2059 47.3035 657738.1374 6860674.3110 52.1542 657741.9378 6860684.5201 52.1543 657736.8475 6860686.4150 47.3037 657733.0471 6860676.2059 47.3035</gml:posList>
                    </gml:LinearRing>
                  </gml:exterior>
                </gml:Polygon>
              </gml:surfaceMember>
            </gml:MultiSurface>
          </bldg:lod2MultiSurface>
        </bldg:RoofSurface>
      </bldg:boundedBy>
      <bldg:boundedBy>
        <bldg:RoofSurface gml:id="building_018_s111">
          <bldg:lod2MultiSurface>
            <gml:MultiSurface srsName="EPSG:2154" srsDimension="3">
              <gml:surfaceMember>
                <gml:Polygon>
                  <gml:exterior>
                    <gml:LinearRing>
                      <gml:posList>657743.2276 6860672.4161 47.3036 657747.0281 6860682.6253 47.3037 657741.9378 6860684.5201 52.1543 657738.1374 6860674.3110 52.1542 657743.2276 6860672.4161 47.3036</gml:posList>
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
