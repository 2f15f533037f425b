// The text's OBJ loader (lessons.md L7), step by step, kept as a baseline for cpu_benchmarks.
// Not for the lessons: common/objloader.cpp is the loader they use. This copy keeps the text's
// algorithm on purpose: one fscanf("%s") per line header, "%f %f %f\n" for v / vn, "%f %f\n"
// for vt, the 9-match face fscanf, upstream's fgets that eats any other line, and the
// de-indexing loop at the end. What it does not check (index range, faces that are not
// v/vt/vn triangles, headers past 127 characters) it does not check here either.
#include <cstdio>
#include <cstring>
#include <vector>

#include <glm/glm.hpp>

namespace bench {

bool text_loadOBJ(const char* path, std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                  std::vector<glm::vec3>& out_normals) {
    // The text prints "Loading OBJ file ..." here; left out so the benchmark's table stays readable.
    std::vector<unsigned int> vertexIndices, uvIndices, normalIndices;
    std::vector<glm::vec3> temp_vertices;
    std::vector<glm::vec2> temp_uvs;
    std::vector<glm::vec3> temp_normals;

    FILE* file = std::fopen(path, "r");
    if (file == NULL) {
        std::printf("Impossible to open the file !\n");
        return false;
    }

    int ignored = 0;  // the text ignores what fscanf returns for v, vt, vn; so does this copy
    while (1) {
        char lineHeader[128];
        // read the first word of the line
        int res = std::fscanf(file, "%s", lineHeader);
        if (res == EOF) break;  // EOF = End Of File. Quit the loop.

        // else : parse lineHeader
        if (std::strcmp(lineHeader, "v") == 0) {
            glm::vec3 vertex;
            ignored += std::fscanf(file, "%f %f %f\n", &vertex.x, &vertex.y, &vertex.z);
            temp_vertices.push_back(vertex);
        } else if (std::strcmp(lineHeader, "vt") == 0) {
            glm::vec2 uv;
            ignored += std::fscanf(file, "%f %f\n", &uv.x, &uv.y);
            temp_uvs.push_back(uv);
        } else if (std::strcmp(lineHeader, "vn") == 0) {
            glm::vec3 normal;
            ignored += std::fscanf(file, "%f %f %f\n", &normal.x, &normal.y, &normal.z);
            temp_normals.push_back(normal);
        } else if (std::strcmp(lineHeader, "f") == 0) {
            unsigned int vertexIndex[3], uvIndex[3], normalIndex[3];  // read with %d, as the text does
            int matches = std::fscanf(file, "%d/%d/%d %d/%d/%d %d/%d/%d\n", &vertexIndex[0], &uvIndex[0],
                                      &normalIndex[0], &vertexIndex[1], &uvIndex[1], &normalIndex[1],
                                      &vertexIndex[2], &uvIndex[2], &normalIndex[2]);
            if (matches != 9) {
                std::printf("File can't be read by our simple parser :-( Try exporting with other options\n");
                std::fclose(file);
                return false;
            }
            for (int k = 0; k < 3; k++) {
                vertexIndices.push_back(vertexIndex[k]);
                uvIndices.push_back(uvIndex[k]);
                normalIndices.push_back(normalIndex[k]);
            }
        } else {
            // Probably a comment, eat up the rest of the line (upstream; the text omits this branch)
            char stupidBuffer[1000];
            // Stopping on NULL (end of file) changes nothing: the next fscanf would say EOF.
            if (std::fgets(stupidBuffer, 1000, file) == NULL) break;
        }
    }
    (void)ignored;

    // For each vertex of each triangle
    for (unsigned int i = 0; i < vertexIndices.size(); i++) {
        unsigned int vertexIndex = vertexIndices[i];
        unsigned int uvIndex = uvIndices[i];
        unsigned int normalIndex = normalIndices[i];
        // OBJ indices start at 1, C++ indices at 0
        out_vertices.push_back(temp_vertices[vertexIndex - 1]);
        out_uvs.push_back(temp_uvs[uvIndex - 1]);
        out_normals.push_back(temp_normals[normalIndex - 1]);
    }
    std::fclose(file);
    return true;
}

}  // namespace bench
