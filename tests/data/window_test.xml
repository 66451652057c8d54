<!-- The window tests' scene (tests/viewer, tests/apps/engine/test_window.cpp): an emissive red
     sphere right of centre, clear of the menu (which opens at the top left), and a lit white
     sphere left of centre under the menu, on black. -->
<world>
    <window width="640" height="480" />
    <camera>
        <position x="0" y="0" z="5" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="100" />
    </camera>
    <lights>
        <light type="point" posx="0" posy="0" posz="5" />
    </lights>
    <group>
        <group>
            <transform>
                <translate x="2" y="0" z="0" />
            </transform>
            <models>
                <model file="sphere.3d">
                    <color>
                        <diffuse R="0" G="0" B="0" />
                        <ambient R="0" G="0" B="0" />
                        <specular R="0" G="0" B="0" />
                        <emissive R="255" G="0" B="0" />
                        <shininess value="0" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="-2" y="0" z="0" />
            </transform>
            <models>
                <model file="sphere.3d">
                    <color>
                        <diffuse R="200" G="200" B="200" />
                        <ambient R="20" G="20" B="20" />
                        <specular R="255" G="255" B="255" />
                        <emissive R="0" G="0" B="0" />
                        <shininess value="32" />
                    </color>
                </model>
            </models>
        </group>
    </group>
</world>
