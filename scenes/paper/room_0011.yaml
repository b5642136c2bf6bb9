format: pipetool/scene-1
name: room_0011
cell: 0.1
room: [10.0, 7.7, 3.7]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.7]
- kind: column
  min: [0.0, 7.3, 0.0]
  max: [0.4, 7.7, 3.7]
- kind: column
  min: [0.0, 3.6, 0.0]
  max: [0.4, 4.0, 3.7]
- kind: column
  min: [9.6, 0.0, 0.0]
  max: [10.0, 0.4, 3.7]
- kind: column
  min: [9.6, 7.3, 0.0]
  max: [10.0, 7.7, 3.7]
- kind: column
  min: [9.6, 3.6, 0.0]
  max: [10.0, 4.0, 3.7]
- kind: column
  min: [4.8, 0.0, 0.0]
  max: [5.2, 0.4, 3.7]
- kind: column
  min: [4.8, 7.3, 0.0]
  max: [5.2, 7.7, 3.7]
- kind: column
  min: [4.8, 3.6, 0.0]
  max: [5.2, 4.0, 3.7]
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [10.0, 0.4, 3.7]
  role: main
- kind: beam
  min: [0.0, 7.3, 3.1]
  max: [10.0, 7.7, 3.7]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [0.4, 7.7, 3.7]
  role: main
- kind: beam
  min: [9.6, 0.0, 3.1]
  max: [10.0, 7.7, 3.7]
  role: main
- kind: beam
  min: [4.8, 0.0, 3.1]
  max: [5.2, 7.7, 3.7]
  role: main
- kind: beam
  min: [0.0, 3.6, 3.1]
  max: [10.0, 4.0, 3.7]
  role: main
- kind: beam
  min: [0.0, 2.0, 3.4]
  max: [10.0, 2.2, 3.7]
  role: secondary
- kind: beam
  min: [0.0, 5.3, 3.4]
  max: [10.0, 5.5, 3.7]
  role: secondary
pipes:
- id: p1
  start: [9.15, 0.0, 2.15]
  end: [1.25, 7.7, 1.65]
  diameter: 0.1
