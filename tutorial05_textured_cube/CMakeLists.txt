ogl_add_lesson(tutorial05_textured_cube tutorial05.cpp)
ogl_lesson_assets(tutorial05_textured_cube uvtemplate.bmp uvtemplate.tga uvtemplate.DDS
  uvtemplate_dxt3.DDS uvtemplate_dxt5.DDS uvtemplate_rgba.DDS
  uvtemplate_nomips.DDS uvtemplate_dxt3_nomips.DDS uvtemplate_dxt5_nomips.DDS uvtemplate_rgba_nomips.DDS)
